"""One simulation run: for each scan, the sensor's pose at every beam, ray casting, the sensor
model, wheel odometry and the ground truth. ROS-free; ros_messages.py turns frames into messages."""
from dataclasses import dataclass
import math

import numpy as np

from .raycast import RayHits, cast_rays
from .sensor_model import ideal_ranges, measured_ranges
from .wheel_odometry import WheelOdometry

MOVING_SPEED = 1e-6  # m/s, above which a ground-truth object counts as moving


@dataclass
class ObjectTruth:
    """Ground truth of the objects present at a scan's stamp, in the world frame."""
    ids: np.ndarray          # (K,)
    kinds: list              # (K,) str
    positions: np.ndarray    # (K, 2) m
    velocities: np.ndarray   # (K, 2) m/s
    moving: np.ndarray       # (K,) bool
    beams: np.ndarray        # (K,) beams of this scan that returned from the object
    displacements: np.ndarray  # (K,) m moved over the last displacement_window seconds
    outlines: list           # (K,) arrays (M, 2) m
    first_seen: np.ndarray   # (K,) s, when the object appeared


@dataclass
class SimFrame:
    """Everything simulated for one scan; stamp is the scenario time (s) of its first beam."""
    stamp: float
    ranges: np.ndarray        # m, noisy (REP-117 codes)
    ideal_ranges: np.ndarray  # m, noise-free
    robot_pose: np.ndarray    # (3,) true base_link pose in the world
    robot_velocity: np.ndarray  # (2,) true forward speed m/s and turn rate rad/s
    sensor_pose: np.ndarray   # (3,) true scanner pose in the world (with mounting jitter)
    mount_pose: np.ndarray    # (3,) true scanner pose on base_link (with jitter)
    odom_pose: np.ndarray     # (3,) wheel odometry pose in the odom frame
    odom_velocity: np.ndarray  # (2,) wheel odometry forward speed and turn rate
    objects: ObjectTruth


def compose(pose, local):
    """Poses (..., 3) of local poses (..., 3) expressed in pose frames (..., 3)."""
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    return np.stack([pose[..., 0] + c * local[..., 0] - s * local[..., 1],
                     pose[..., 1] + s * local[..., 0] + c * local[..., 1],
                     pose[..., 2] + local[..., 2]], axis=-1)


class Simulator:
    """Steps a World scan by scan. Random streams (noise, odometry, mounting jitter) come from
    one seed and are independent of each other."""

    def __init__(self, world, seed=0, displacement_window=0.25):
        self.world = world
        self.scanner = world.scanner
        self.displacement_window = displacement_window
        noise_seed, odometry_seed, jitter_seed = np.random.SeedSequence(seed).spawn(3)
        self.noise_rng = np.random.default_rng(noise_seed)
        self.jitter_rng = np.random.default_rng(jitter_seed)
        self.odometry = WheelOdometry(world.odometry, np.random.default_rng(odometry_seed))
        self.static_primitives = world.static_primitives()
        self.moving_primitives, self.body_owner = world.moving_primitives()
        self.beam_offsets = np.arange(self.scanner.beams) * self.scanner.time_increment
        self.beam_angles = self.scanner.beam_angles()
        self._last = None  # (stamp, odometer, heading) of the previous scan
        static = world.static_objects
        self._static_ids = np.array([o.id for o in static], dtype=int)
        self._static_positions = np.array([o.position for o in static]).reshape(-1, 2)
        self._static_kinds = [o.kind for o in static]
        self._static_outlines = [o.outline for o in static]

    def scan_times(self, duration):
        """s, scenario times of the scans in [0, duration)."""
        count = int(np.floor(duration / self.scanner.scan_time + 1e-9))
        return self.scanner.scan_time * np.arange(count)

    def step(self, stamp):
        """Simulates the scan whose first beam is taken at scenario time stamp (s); successive
        calls (and batches) must have increasing stamps."""
        return self.step_batch(np.array([stamp]))[0]

    def step_batch(self, stamps):
        """SimFrames of scans starting at the increasing scenario times stamps (s), simulated
        together. Random draws are made scan by scan, so the result does not depend on how the
        scans are batched."""
        world, scanner = self.world, self.scanner
        stamps = np.asarray(stamps, dtype=float)
        count = len(stamps)
        offsets = self.beam_offsets if world.motion_during_sweep else np.zeros(scanner.beams)
        times = stamps[:, None] + offsets                                            # (K, B)
        nominal = np.array([world.mount.x, world.mount.y, world.mount.yaw])
        sigma = np.array([world.mount.jitter_xy, world.mount.jitter_xy, world.mount.jitter_yaw])
        mounts = np.array([nominal + sigma * self.jitter_rng.standard_normal(3) for _ in range(count)])
        robot_poses = world.robot.poses(times.ravel()).reshape(count, scanner.beams, 3)
        sensor_poses = compose(robot_poses, mounts[:, None, :])
        directions = sensor_poses[..., 2] + self.beam_angles

        # obstacle states at each sweep's first and last beam, and a displacement window earlier
        moving = world.moving_objects
        state_times = np.concatenate([times[:, 0], times[:, -1], stamps - self.displacement_window])
        states = [o.obstacle.path.state(state_times) for o in moving]
        present = np.array([[o.obstacle.path.appear <= t < o.obstacle.path.leave for o in moving]
                            for t in stamps], dtype=bool).reshape(count, len(moving))
        body_poses = np.zeros((count, 0, 2, 3))
        if len(self.body_owner):
            poses = [o.obstacle.body_poses(state) for o, state in zip(moving, states)]  # (n, 3K, 3)
            poses = np.concatenate(poses, axis=0).reshape(len(self.body_owner), 3, count, 3)
            body_poses = poses[:, :2].transpose(2, 0, 1, 3)                            # (K, N, 2, 3)
        outlines = [o.obstacle.outlines(state) for o, state in zip(moving, states)]
        hits = cast_rays(sensor_poses[..., :2], directions, self.static_primitives,
                         self.moving_primitives, body_poses, present[:, self.body_owner])
        ideal = ideal_ranges(scanner, hits)
        travelled = world.robot.distance(stamps)
        velocities = world.robot.velocities(stamps)
        frames = []
        for k, stamp in enumerate(stamps):
            scan_hits = RayHits(hits.ranges[k], hits.objects[k], hits.materials[k], hits.incidence_cos[k])
            ranges = measured_ranges(scanner, scan_hits, self.noise_rng)
            odom_pose = self._odometry_step(stamp, travelled[k], robot_poses[k, 0, 2])
            frames.append(SimFrame(
                stamp=float(stamp), ranges=ranges, ideal_ranges=ideal[k], robot_pose=robot_poses[k, 0],
                robot_velocity=velocities[k], sensor_pose=sensor_poses[k, 0], mount_pose=mounts[k],
                odom_pose=odom_pose, odom_velocity=self.odometry.velocity.copy(),
                objects=self._truth(k, count, states, outlines, present[k],
                                    np.where(np.isfinite(ranges), hits.objects[k], -1))))
        return frames

    def _odometry_step(self, stamp, travelled, heading):
        """Wheel odometry pose after the true motion since the previous scan."""
        if self._last is None:
            distance_step = heading_step = dt = 0.0
        else:
            distance_step = travelled - self._last[1]
            heading_step = heading - self._last[2]
            dt = stamp - self._last[0]
        self._last = (stamp, travelled, heading)
        return self.odometry.update(distance_step, heading_step, dt)

    def _truth(self, k, count, states, outlines, present, hit_objects):
        """ObjectTruth of scan k of a batch of count scans; states and outlines: each moving
        obstacle's PathState and outlines at the first beams, the last beams and
        displacement_window before the stamps; hit_objects: per beam, the object it returned
        from (-1: none, or no return: beyond the detection range, or dropped)."""
        moving = self.world.moving_objects
        static_count = len(self._static_ids)
        beams = np.bincount(hit_objects[hit_objects >= 0], minlength=static_count + len(moving))
        ids = [self._static_ids]
        positions = [self._static_positions]
        velocities = [np.zeros((static_count, 2))]
        displacements = [np.zeros(static_count)]
        kinds = list(self._static_kinds)
        outline_list = list(self._static_outlines)
        first_seen = [np.zeros(static_count)]
        beam_counts = [beams[:static_count]]
        for index in np.flatnonzero(present):
            obj = moving[index]
            state = states[index]
            now = state.positions[k]
            before = state.positions[2 * count + k]
            ids.append(np.array([obj.id]))
            positions.append(now[None])
            velocities.append(state.velocities[k][None])
            displacements.append(np.array([math.hypot(now[0] - before[0], now[1] - before[1])]))
            kinds.append(obj.kind)
            outline_list.append(outlines[index][k])
            first_seen.append(np.array([obj.obstacle.path.appear]))
            beam_counts.append(beams[static_count + index:static_count + index + 1])
        velocity = np.concatenate(velocities)
        return ObjectTruth(
            ids=np.concatenate(ids), kinds=kinds, positions=np.concatenate(positions),
            velocities=velocity, moving=np.hypot(velocity[:, 0], velocity[:, 1]) > MOVING_SPEED,
            beams=np.concatenate(beam_counts), displacements=np.concatenate(displacements),
            outlines=outline_list, first_seen=np.concatenate(first_seen))
