"""evaluate end to end on bags written here (known answers) and on the real figure-eight recording."""
import json
import math
import os
import pathlib

import numpy as np
import pytest
import rosbag
import rospy
from geometry_msgs.msg import Point, PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

from laser_moving_obstacles.evaluation.evaluate_cli import main as evaluate_main
from laser_moving_obstacles.evaluation.evaluate_run import evaluate
from laser_moving_obstacles.msg import MovingObstacle, MovingObstacleArray

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
SCANS, PERIOD, START = 40, 0.1, 1000.0


def sensor_pose_at(index):
    """The robot drives along x at 0.5 m/s, heading 30 deg."""
    return 0.05 * index * math.cos(math.radians(30)), 0.05 * index * math.sin(math.radians(30)), math.radians(30)


def set_pose(pose, x, y, yaw):
    pose.position.x, pose.position.y = x, y
    pose.orientation.z, pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)


def in_world(x, y, yaw, local):
    return x + math.cos(yaw) * local[0] - math.sin(yaw) * local[1], y + math.sin(yaw) * local[0] + math.cos(yaw) * local[1]


def obstacle(object_id, state, world_xy, observations=3, displacement=0.0, outline=(), reason=0):
    message = MovingObstacle(id=object_id, state=state, observations=observations, displacement=displacement,
                             reason=reason)
    message.position.x, message.position.y = world_xy
    message.outline = [Point(x=px, y=py) for px, py in outline]
    return message


def write_bags(tmp_path):
    """Truth: a person 2 m ahead of the sensor, moving from scan 10 on, and a static box. Run: the
    person reported MOVING from scan 14 at 0.1 m off, one false MOVING object at scan 5, and a
    laser odometry equal to the truth."""
    run_path, truth_path = tmp_path / 'run.bag', tmp_path / 'truth.bag'
    with rosbag.Bag(str(run_path), 'w') as run, rosbag.Bag(str(truth_path), 'w') as truth:
        for index in range(SCANS):
            stamp = rospy.Time.from_sec(START + PERIOD * index)
            x, y, yaw = sensor_pose_at(index)
            person_moves = index >= 10
            truth_array = MovingObstacleArray()
            truth_array.header.stamp, truth_array.header.frame_id = stamp, 'world'
            set_pose(truth_array.sensor_pose, x, y, yaw)
            truth_array.obstacles = [obstacle(1, 2 if person_moves else 1, in_world(x, y, yaw, (2.0, 0.0))),
                                     obstacle(2, 1, (5.0, 5.0))]
            truth.write('/ground_truth/obstacles', truth_array, stamp)
            reference = Odometry()
            reference.header.stamp = stamp
            set_pose(reference.pose.pose, x, y, yaw)
            truth.write('/ground_truth/pose', reference, stamp)
            wheels = Odometry()
            wheels.header.stamp = stamp
            set_pose(wheels.pose.pose, 1.1 * x, 1.1 * y, yaw)     # the input's wheels: 10 % too far
            truth.write('/odom', wheels, stamp)
            array = MovingObstacleArray()
            array.header.stamp, array.header.frame_id = stamp, 'odom'
            set_pose(array.sensor_pose, x, y, yaw)
            reported = index >= 14
            wall = [in_world(x, y, yaw, (3.0, v)) for v in (-1.0, 0.0, 1.0)]
            array.obstacles = [obstacle(7, 2 if reported else 1, in_world(x, y, yaw, (2.1, 0.0)),
                                        displacement=0.5 if reported else 0.05, reason=MovingObstacle.REASON_DISPLACEMENT),
                               obstacle(8, 1, in_world(x, y, yaw, (3.0, 0.0)), displacement=0.01, outline=wall)]
            if index == 5:
                array.obstacles.append(obstacle(9, 2, in_world(x, y, yaw, (-3.0, 0.0)), displacement=0.3,
                                                reason=MovingObstacle.REASON_FREE_SPACE_ENTRY))
            run.write('/moving_obstacles', array, stamp)
            odometry = Odometry()
            odometry.header.stamp = stamp
            set_pose(odometry.pose.pose, x + 1.0, y - 2.0, yaw)     # same path, shifted odom origin
            run.write('/laser_odom', odometry, stamp)
            for topic, offset in (('/scan', 0.01), ('/scan_ideal', 0.0)):
                scan = LaserScan(angle_min=-math.pi / 2, angle_increment=math.pi / 180, range_max=30.0)
                scan.header.stamp = stamp
                angles = scan.angle_min + scan.angle_increment * np.arange(181)
                scan.ranges = list(np.where(np.abs(angles) < 0.5, 3.0 / np.cos(angles), np.inf) + offset)
                truth.write(topic, scan, stamp)
    return run_path, truth_path


def test_evaluation_of_a_known_run(tmp_path):
    run_path, truth_path = write_bags(tmp_path)
    out = tmp_path / 'out'
    metrics = evaluate(run_path, truth_path, out)
    written = json.loads((out / 'metrics.json').read_text())
    assert written['inputs']['ground_truth_kind'] == 'bag'
    loose = written['detection']['precision_recall'][0]
    # The person moves in 30 scans, is reported in 26 of them; one false alarm at scan 5.
    assert (loose['true_positives'], loose['false_positives'], loose['false_negatives']) == (26, 1, 4)
    assert written['detection']['latency']['events'][0]['latency_scans'] == 4
    assert written['detection']['latency']['mean_s'] == pytest.approx(4 * PERIOD, abs=1e-6)
    assert written['detection']['static_scenes'] == {'settle_s': 0.5, 'static_scans': 10, 'false_moving': 1,
                                                     'per_1000_scans': 100.0}
    assert written['detection']['clear_mot']['id_switches'] == 0
    # Why: the person reported STATIC by its displacement in the 4 scans it was missed; the false alarm
    # an entry into free space.
    assert written['detection']['errors'] == {
        'gate_m': 0.5, 'missed': [{'what': 'STATIC displacement', 'count': 4}],
        'false_moving': [{'reason': 'MOVING free space entry', 'count': 1}]}
    assert written['odometry']['laser_odom']['absolute']['rmse_m'] == pytest.approx(0.0, abs=1e-6)
    # the input's own wheel odometry, from the simulator's bag, as the yardstick
    assert written['odometry']['odom (input)']['relative']['translation_percent'] == pytest.approx(10.0, abs=0.5)
    row, = written['simplification']['objects']
    assert row['id'] == 8
    assert row['rmse_noise_mm'] == pytest.approx(10.0, abs=1e-3)
    assert row['rmse_simplified_mm'] == pytest.approx(0.0, abs=1e-3)
    for name in ('trajectory.png', 'objects_over_time.png', 'displacement.png', 'precision_recall.png', 'report.md'):
        assert (out / name).stat().st_size > 1000, name
    assert '| 0.50 | 26 | 1 | 4 |' in (out / 'report.md').read_text()
    assert '| STATIC displacement | 4 |' in (out / 'report.md').read_text()
    assert loose['on_moving_objects'] == 0   # the false alarm at scan 5 is 5 m from the person
    assert metrics['detection']['precision_recall'][0]['precision'] == pytest.approx(26 / 27)


def test_csv_ground_truth_gives_the_same_detection_counts(tmp_path):
    run_path, _ = write_bags(tmp_path)
    lines = ['stamp,id,x,y,moving,beams']
    for index in range(SCANS):
        lines.append('%.6f,1,2.0,0.0,%d,12' % (START + PERIOD * index, index >= 10))
    csv_path = tmp_path / 'people.csv'
    csv_path.write_text('\n'.join(lines) + '\n')
    assert evaluate_main(['evaluate', '--run', str(run_path), '--ground-truth', str(csv_path),
                          '--out', str(tmp_path / 'csv'), '--no-plots']) == 0
    loose = json.loads((tmp_path / 'csv' / 'metrics.json').read_text())['detection']['precision_recall'][0]
    assert (loose['true_positives'], loose['false_positives'], loose['false_negatives']) == (26, 1, 4)


@pytest.mark.skipif(not (DATA / 'sick_figure8_malaga_with_reference.bag').exists(),
                    reason='real recordings not found in %s' % DATA)
def test_wheel_odometry_of_the_figure_eight_against_its_reference(tmp_path):
    metrics = evaluate(DATA / 'sick_figure8_malaga_with_reference.bag',
                       DATA / 'sick_figure8_malaga_reference_tum.txt', tmp_path)
    wheel = metrics['odometry']['odom']
    assert wheel['absolute']['poses'] == 342
    assert wheel['absolute']['rmse_m'] == pytest.approx(0.39, abs=0.02)
    assert 50.0 < wheel['relative']['distance_travelled_m'] < 150.0


def test_a_person_gives_the_outlines_of_its_legs_not_one_joining_them():
    from laser_moving_obstacles.evaluation.loaders import outlines_in_sensor_frame
    from laser_moving_obstacles.msg import MovingObstaclePart
    array = MovingObstacleArray()
    array.sensor_pose.position.x = 1.0
    array.sensor_pose.orientation.w = 1.0
    person = MovingObstacle(id=7, outline=[Point(3.0, 0.0, 0.0), Point(3.0, 0.1, 0.0),
                                           Point(3.0, 0.3, 0.0), Point(3.0, 0.4, 0.0)])
    person.parts = [MovingObstaclePart(id=1, outline=[Point(3.0, 0.0, 0.0), Point(3.0, 0.1, 0.0)]),
                    MovingObstaclePart(id=2, outline=[Point(3.0, 0.3, 0.0), Point(3.0, 0.4, 0.0)])]
    wall = MovingObstacle(id=3, outline=[Point(5.0, -1.0, 0.0), Point(5.0, 1.0, 0.0)])
    array.obstacles = [person, wall]
    outlines = outlines_in_sensor_frame(array)
    assert [i for i, _ in outlines] == [1, 2, 3]
    np.testing.assert_allclose(outlines[1][1], [[2.0, 0.3], [2.0, 0.4]])
    np.testing.assert_allclose(outlines[2][1], [[4.0, -1.0], [4.0, 1.0]])
