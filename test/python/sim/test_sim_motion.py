"""Motion of the robot and the obstacles, wheel odometry, and the ground truth of a run."""
import math
import textwrap

import numpy as np
import pytest

from laser_moving_obstacles.sim.moving_obstacles import WalkingPerson
from laser_moving_obstacles.sim.robot_trajectory import ProfilePiece, RobotTrajectory, pieces_from_waypoints
from laser_moving_obstacles.sim.simulation import Simulator
from laser_moving_obstacles.sim.waypoint_path import WaypointPath
from laser_moving_obstacles.sim.wheel_odometry import WheelOdometry
from laser_moving_obstacles.sim.world import OdometryErrors
from laser_moving_obstacles.sim.world_file import load_world, parse_world

CROSSING = '''\
scanner: {mount: {x: 0.1}}
robot:
  start: {x: 0, y: 0, yaw: 0}
  waypoints: [{x: 2, y: 0, speed: 0.5}, {x: 2, y: 1, speed: 0.4, wait: 1.0}]
static:
  - {type: wall, points: [[-6, -6], [6, -6], [6, 6], [-6, 6]], closed: true}
  - {type: box, center: [4, -2], size: [0.6, 0.4], yaw: 0.3}
moving:
  - {type: person, start: 0.5, appear: 0.2, leave: 7.0,
     waypoints: [{x: 4, y: 3}, {x: 4, y: -1, speed: 1.0, wait: 1.0}, {x: 2, y: -1, speed: 1.0}]}
  - {type: box, size: [0.5, 0.4], loop: true, waypoints: [{x: -3, y: 2}, {x: -3, y: -2, speed: 0.7}]}
'''


def test_ground_truth_velocity_is_the_finite_difference_of_positions():
    world = parse_world(CROSSING, 'crossing.yaml')
    simulator = Simulator(world, seed=1)
    frames = [simulator.step(t) for t in simulator.scan_times(9.0)]
    checked = 0
    for before, after in zip(frames, frames[1:]):
        dt = after.stamp - before.stamp
        for k, object_id in enumerate(after.objects.ids):
            matches = np.flatnonzero(before.objects.ids == object_id)
            if not len(matches):
                continue
            j = matches[0]
            difference = (after.objects.positions[k] - before.objects.positions[j]) / dt
            if np.allclose(before.objects.velocities[j], after.objects.velocities[k]):
                np.testing.assert_allclose(difference, after.objects.velocities[k], atol=1e-9)
                checked += 1
    assert checked > 1000
    # the robot: forward speed and turn rate against the finite difference of the true pose
    for before, after in zip(frames, frames[1:]):
        if np.allclose(before.robot_velocity, after.robot_velocity):
            dt = after.stamp - before.stamp
            step = after.robot_pose - before.robot_pose
            assert math.hypot(step[0], step[1]) / dt == pytest.approx(abs(before.robot_velocity[0]), abs=1e-9)
            assert step[2] / dt == pytest.approx(before.robot_velocity[1], abs=1e-9)


def test_obstacles_appear_start_wait_and_leave_as_configured():
    world = parse_world(CROSSING, 'crossing.yaml')
    simulator = Simulator(world, seed=2)
    person_id = world.moving_objects[0].id
    by_time = {round(t, 3): simulator.step(t) for t in simulator.scan_times(8.0)}

    def person(t):
        truth = by_time[t].objects
        index = np.flatnonzero(truth.ids == person_id)
        return (truth.positions[index[0]], truth.moving[index[0]]) if len(index) else None

    assert person(0.1) is None                                   # before appear
    position, moving = person(0.3)                               # standing until start
    assert not moving and np.allclose(position, [4, 3], atol=1e-12)
    # walks 4 m at 1 m/s from 0.5 s, waits 1 s at (4, -1), walks on towards (2, -1)
    position, moving = person(2.5)
    assert moving and np.allclose(position, [4, 1], atol=1e-9)
    position, moving = person(5.0)
    assert not moving and np.allclose(position, [4, -1], atol=1e-9)
    position, moving = person(6.5)
    assert moving and np.allclose(position, [3, -1], atol=1e-9)
    assert person(6.975) is not None and person(7.0) is None     # leaves at 7 s


def test_walking_person_legs_swing_in_antiphase_with_the_configured_stride():
    path = WaypointPath([{'x': 0, 'y': 0}, {'x': 10, 'y': 0, 'speed': 1.25}])
    person = WalkingPerson(path, leg_radius=0.06, leg_separation=0.2, stride_length=1.0, swing_amplitude=0.15)
    times = np.linspace(0, 8, 801)
    legs = person.leg_positions(path.state(times))
    body = path.state(times).positions
    along = legs[:, :, 0] - body[:, 0]
    across = legs[:, :, 1] - body[:, 1]
    np.testing.assert_allclose(across[0], 0.1, atol=1e-12)      # left leg
    np.testing.assert_allclose(across[1], -0.1, atol=1e-12)
    np.testing.assert_allclose(along[0], -along[1], atol=1e-12)
    assert along[0].max() == pytest.approx(0.15, abs=1e-3)
    # one gait cycle per stride_length: period 1.0 m / 1.25 m/s = 0.8 s
    expected = 0.15 * np.sin(2 * np.pi * 1.25 * times / 1.0)
    np.testing.assert_allclose(along[0], expected, atol=1e-9)
    # standing: legs frozen
    still = person.leg_positions(path.state(np.array([9.0, 10.0])))
    np.testing.assert_allclose(still[:, 0], still[:, 1], atol=1e-12)


def test_robot_waypoints_turn_on_the_spot_and_drive_straight():
    pieces = pieces_from_waypoints((0, 0, 0), [{'x': 1, 'y': 0, 'speed': 0.5},
                                               {'x': 1, 'y': 1, 'speed': 0.25, 'wait': 2.0}], turn_rate=0.5)
    robot = RobotTrajectory((0, 0, 0), pieces)
    # 2 s straight, pi/2 / 0.5 s turn on the spot, 4 s straight, 2 s wait
    turn = math.pi / 2 / 0.5
    poses = robot.poses(np.array([2.0, 2.0 + turn / 2, 2.0 + turn, 2.0 + turn + 4.0, 2.0 + turn + 5.0]))
    np.testing.assert_allclose(poses[0], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(poses[1], [1, 0, math.pi / 4], atol=1e-12)
    np.testing.assert_allclose(poses[2], [1, 0, math.pi / 2], atol=1e-12)
    np.testing.assert_allclose(poses[3], [1, 1, math.pi / 2], atol=1e-12)
    np.testing.assert_allclose(poses[4], [1, 1, math.pi / 2], atol=1e-12)
    assert robot.distance(np.array([100.0]))[0] == pytest.approx(2.0, abs=1e-12)


def test_velocity_profile_arc_is_exact():
    robot = RobotTrajectory((0, 0, 0), [ProfilePiece(math.pi, 1.0, 1.0)])
    pose = robot.poses(np.array([math.pi / 2, math.pi]))
    np.testing.assert_allclose(pose[0], [1, 1, math.pi / 2], atol=1e-12)
    np.testing.assert_allclose(pose[1], [0, 2, math.pi], atol=1e-12)


def integrate(errors, steps, seed=0):
    odometry = WheelOdometry(errors, np.random.default_rng(seed))
    for distance, heading in steps:
        odometry.update(distance, heading, 0.025)
    return odometry.pose


def test_wheel_odometry_without_errors_follows_the_truth():
    steps = [(0.01, 0.0)] * 100 + [(0.0, 0.02)] * 50 + [(0.01, 0.005)] * 100
    robot = RobotTrajectory((0, 0, 0), [ProfilePiece(2.5, 0.4, 0.0), ProfilePiece(1.25, 0.0, 0.8),
                                        ProfilePiece(2.5, 0.4, 0.2)])
    np.testing.assert_allclose(integrate(OdometryErrors(), steps), robot.poses(np.array([6.25]))[0], atol=1e-6)


def test_wheel_odometry_systematic_errors():
    # turning on the spot: a track assumed 2 % too wide under-reports the turn by 1 / 1.02
    pose = integrate(OdometryErrors(track_error=0.02), [(0.0, 0.01)] * 100)
    assert pose[2] == pytest.approx(1.0 / 1.02, rel=1e-9)
    # both wheel radii assumed 1 % too large: 1 % too far
    pose = integrate(OdometryErrors(wheel_radius_error_left=0.01, wheel_radius_error_right=0.01),
                     [(0.01, 0.0)] * 100)
    assert pose[0] == pytest.approx(1.01, rel=1e-9)
    # unequal radii make a straight drive curve: dtheta = (e_r - e_l) ds / track
    pose = integrate(OdometryErrors(wheel_radius_error_left=-0.002, wheel_radius_error_right=0.002),
                     [(0.01, 0.0)] * 100)
    assert pose[2] == pytest.approx(0.004 * 1.0 / 0.4, rel=1e-6)


def test_wheel_noise_grows_with_the_square_root_of_distance():
    errors = OdometryErrors(wheel_noise=0.01)
    finals = np.array([integrate(errors, [(0.01, 0.0)] * 100, seed)[0] for seed in range(400)])
    # each wheel: sigma 0.01 sqrt(0.01) per step; the mean of two wheels over 100 steps
    expected = 0.01 * math.sqrt(0.01) * math.sqrt(100) / math.sqrt(2)
    assert finals.std() == pytest.approx(expected, rel=0.15)
    assert abs(finals.mean() - 1.0) < 5 * expected / math.sqrt(400)


def test_beam_counts_in_the_ground_truth_add_up_to_the_returns():
    world = load_world('table2_ten_objects')
    frame = Simulator(world, seed=3).step(0.0)
    returned = np.isfinite(frame.ranges) & np.isfinite(frame.ideal_ranges)
    assert frame.objects.beams.sum() == np.count_nonzero(returned)
    assert np.all(frame.objects.beams > 0)       # all ten objects are visible from the origin
    assert not frame.objects.moving.any()


def test_a_person_beyond_the_detection_range_is_not_visible():
    # A URG-04LX sees 5.6 m: rays reach the person 8 m away, no return comes back from it.
    world = parse_world(textwrap.dedent('''\
        scanner: {preset: urg04lx}
        robot: {start: {x: 0.0, y: 0.0, yaw: 0.0}}
        static:
          - {type: wall, points: [[-1, -3], [-1, 3]]}
        moving:
          - type: person
            material: bright
            waypoints:
              - {x: 8.0, y: 0.0}
              - {x: 3.0, y: 0.0, speed: 1.0}
        '''), 'far.yaml')
    simulator = Simulator(world, seed=1)
    far, near = simulator.step(0.0), simulator.step(4.5)
    assert far.objects.beams[-1] == 0
    assert near.objects.beams[-1] > 0


def test_loose_mount_jitters_the_true_sensor_pose_only():
    text = CROSSING.replace('scanner: {mount: {x: 0.1}}',
                            'scanner: {mount: {x: 0.1}, loose_mount: {sigma_xy: 0.004, sigma_yaw: 0.003}}')
    simulator = Simulator(parse_world(text, 'loose.yaml'), seed=4)
    mounts = np.array([simulator.step(t).mount_pose for t in simulator.scan_times(20.0)])
    assert mounts[:, 0].mean() == pytest.approx(0.1, abs=5 * 0.004 / math.sqrt(len(mounts)))
    assert mounts[:, 0].std() == pytest.approx(0.004, rel=0.1)
    assert mounts[:, 2].std() == pytest.approx(0.003, rel=0.1)


def test_wheel_slip_episodes_add_travel_the_robot_did_not_make():
    # 100 m straight at 1 m/s, 40 Hz, one episode per 10 m on average, each 0.2-1 m over 1 s
    errors = OdometryErrors(slip_per_metre=0.1, slip_distance_min=0.2, slip_distance_max=1.0, slip_duration=1.0)
    odometry = WheelOdometry(errors, np.random.default_rng(3))
    extra_per_step = []
    for _ in range(4000):
        before = odometry.pose[0]
        odometry.update(0.025, 0.0, 0.025)
        extra_per_step.append(odometry.pose[0] - before - 0.025)
    extra = odometry.pose[0] - 100.0
    assert 4 <= odometry.slips <= 20
    assert 0.2 * odometry.slips <= extra <= 1.0 * odometry.slips + 1e-9
    # an episode reports at most its distance per slip_duration: 1 m/s at most here
    assert max(extra_per_step) <= 1.0 * 0.025 + 1e-9
    assert odometry.pose[2] == pytest.approx(0.0, abs=1e-12)  # both wheels slip: no turn

