"""One simulation run: for each scan, the sensor's pose at every beam, ray casting, the sensor
model, wheel odometry and the ground truth. ROS-free; ros_messages.py turns frames into messages."""
from dataclasses import dataclass
import math

import numpy as np

from .raycast import StaticHitCache, cast_rays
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
    beams: np.ndarray        # (K,) beams of this scan that hit the object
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
        self._present_cache = {}
        self._static_hits = StaticHitCache()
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

    def _moving_subset(self, present):
        """Primitives and body poses of the obstacles present (cached per presence pattern)."""
        key = present.tobytes()
        if key not in self._present_cache:
            p = self.moving_primitives
            keep_body = present[self.body_owner] if len(self.body_owner) else np.zeros(0, bool)
            bodies = np.flatnonzero(keep_body)
            renumber = np.full(len(self.body_owner), -1)
            renumber[bodies] = np.arange(len(bodies))
            seg = keep_body[p.segment_body] if len(p.segment_body) else np.zeros(0, bool)
            circ = keep_body[p.circle_body] if len(p.circle_body) else np.zeros(0, bool)
            subset = type(p)(p.segment_start[seg], p.segment_end[seg], renumber[p.segment_body[seg]],
                             p.segment_object[seg], p.segment_material[seg], p.circle_center[circ],
                             p.circle_radius[circ], renumber[p.circle_body[circ]], p.circle_object[circ],
                             p.circle_material[circ])
            self._present_cache[key] = (subset, bodies)
        return self._present_cache[key]

    def step(self, stamp):
        """Simulates the scan whose first beam is taken at scenario time stamp (s, increasing)."""
        world, scanner = self.world, self.scanner
        times = stamp + self.beam_offsets if world.motion_during_sweep else np.full(scanner.beams, stamp)
        mount = np.array([world.mount.x, world.mount.y, world.mount.yaw])
        jitter = self.jitter_rng.standard_normal(3) * [world.mount.jitter_xy, world.mount.jitter_xy,
                                                     world.mount.jitter_yaw]
        mount = mount + jitter
        robot_poses = world.robot.poses(times)
        sensor_poses = compose(robot_poses, mount)
        directions = sensor_poses[:, 2] + self.beam_angles

        moving = world.moving_objects
        present = np.array([o.obstacle.path.appear <= stamp < o.obstacle.path.leave for o in moving],
                           dtype=bool)
        subset, bodies = self._moving_subset(present)
        # obstacle states at the sweep's first and last beam, and a displacement window earlier
        state_times = np.array([times[0], times[-1], stamp - self.displacement_window])
        states = {i: moving[i].obstacle.path.state(state_times) for i in np.flatnonzero(present)}
        body_poses = np.zeros((0, 2, 3))
        if len(bodies):
            body_poses = np.concatenate([moving[i].obstacle.body_poses(state)[:, :2]
                                         for i, state in states.items()], axis=0)
        hits = cast_rays(sensor_poses[:, :2], directions, self.static_primitives, subset, body_poses,
                         self._static_hits)
        ranges = measured_ranges(scanner, hits, self.noise_rng)
        ideal = ideal_ranges(scanner, hits)

        # wheel odometry from the true motion since the previous scan
        travelled = float(world.robot.distance(times[:1])[0])
        heading = float(robot_poses[0, 2])
        if self._last is None:
            distance_step = heading_step = dt = 0.0
        else:
            distance_step = travelled - self._last[1]
            heading_step = heading - self._last[2]
            dt = stamp - self._last[0]
        self._last = (stamp, travelled, heading)
        odom_pose = self.odometry.update(distance_step, heading_step, dt)

        return SimFrame(
            stamp=stamp, ranges=ranges, ideal_ranges=ideal, robot_pose=robot_poses[0],
            robot_velocity=world.robot.velocities(np.array([stamp]))[0], sensor_pose=sensor_poses[0],
            mount_pose=mount, odom_pose=odom_pose, odom_velocity=self.odometry.velocity.copy(),
            objects=self._truth(states, hits.objects))

    def _truth(self, states, hit_objects):
        """ObjectTruth from the PathStates (at the stamp, the sweep's end, and displacement_window
        before the stamp) of the moving obstacles present, by index."""
        moving = self.world.moving_objects
        object_count = len(self._static_ids) + len(moving)
        beams = np.bincount(hit_objects[hit_objects >= 0], minlength=object_count)
        ids = [self._static_ids]
        positions = [self._static_positions]
        velocities = [np.zeros((len(self._static_ids), 2))]
        displacements = [np.zeros(len(self._static_ids))]
        kinds = list(self._static_kinds)
        outlines = list(self._static_outlines)
        first_seen = [np.zeros(len(self._static_ids))]
        beam_counts = [beams[:len(self._static_ids)]]
        for index, state in states.items():
            obj = moving[index]
            path = obj.obstacle.path
            ids.append(np.array([obj.id]))
            positions.append(state.positions[:1])
            velocities.append(state.velocities[:1])
            step = state.positions[0] - state.positions[2]
            displacements.append(np.array([math.hypot(step[0], step[1])]))
            kinds.append(obj.kind)
            outlines.append(obj.obstacle.outline(state))
            first_seen.append(np.array([path.appear]))
            beam_counts.append(beams[len(self._static_ids) + index:len(self._static_ids) + index + 1])
        velocity = np.concatenate(velocities)
        return ObjectTruth(
            ids=np.concatenate(ids), kinds=kinds, positions=np.concatenate(positions),
            velocities=velocity, moving=np.hypot(velocity[:, 0], velocity[:, 1]) > MOVING_SPEED,
            beams=np.concatenate(beam_counts), displacements=np.concatenate(displacements),
            outlines=outlines, first_seen=np.concatenate(first_seen))
