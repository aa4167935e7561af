"""make_ground_truth end to end on bags written here (its CSV as evaluate reads it, its errors),
and evaluate on truth where nothing moves (a CSV with a header only, or scans without objects)."""
import json

import numpy as np
import pytest
import rosbag
import rospy
from sensor_msgs.msg import LaserScan

from laser_moving_obstacles.evaluation.evaluate_cli import main as evaluate_main
from laser_moving_obstacles.evaluation.ground_truth_cli import main as make_ground_truth
from laser_moving_obstacles.evaluation.loaders import read_object_csv
from laser_moving_obstacles.msg import MovingObstacle, MovingObstacleArray
from synthetic_scans import (ANGLE_INCREMENT, ANGLE_MIN, PERIOD, RANGE_MAX, START, scan_ranges,
                             walking_person)

SCANS = 40


def scan_message(ranges, index):
    message = LaserScan(angle_min=ANGLE_MIN, angle_increment=ANGLE_INCREMENT, range_min=0.05, range_max=RANGE_MAX)
    message.angle_max = ANGLE_MIN + ANGLE_INCREMENT * (len(ranges) - 1)
    message.header.stamp, message.header.frame_id = rospy.Time.from_sec(START + PERIOD * index), 'laser'
    message.ranges = [float(r) for r in ranges]
    return message


def write_scan_bag(path, moving_robot=False):
    """A person walking past a still scanner (or the room seen from a wandering one); scan 7 has
    fewer beams, as if from another scanner."""
    person = walking_person(SCANS, 5, (2.5, -2.0), (0.0, 1.0))
    rng = np.random.default_rng(4)
    with rosbag.Bag(str(path), 'w') as bag:
        for index in range(SCANS):
            pose = (0.1 * index, 0.5 * np.sin(index), 0.05 * index) if moving_robot else (0.0, 0.0, 0.0)
            ranges = scan_ranges([] if moving_robot else person[index][1], pose=pose, rng=rng)
            message = scan_message(ranges[:100] if index == 7 else ranges, index)
            bag.write('/front_scan', message, message.header.stamp)
    return person


def run_tool(tmp_path, capsys, *arguments):
    status = make_ground_truth(['make_ground_truth'] + [str(a) for a in arguments])
    out, err = capsys.readouterr()
    return status, out, err


def test_the_csv_of_a_walking_person_reads_back_in_evaluate(tmp_path, capsys):
    bag = tmp_path / 'walk.bag'
    person = write_scan_bag(bag)
    status, out, err = run_tool(tmp_path, capsys, '--input', bag, '--scan-topic', '/front_scan',
                                '--output', tmp_path / 'truth.csv', '--plot', tmp_path / 'plots')
    assert status == 0, err
    assert 'skipped 1 scan(s) of /front_scan whose beams differ' in out
    header = (tmp_path / 'truth.csv').read_text().splitlines()[0]
    assert header == 'stamp,id,x,y,moving,beams'
    scans = read_object_csv(tmp_path / 'truth.csv')
    assert len(scans) == SCANS - 1
    for objects in scans:
        index = int(round((objects.stamp - START) / PERIOD))
        assert len(objects) == 1 and objects.visible.all()
        assert np.linalg.norm(objects.positions[0] - person[index][0]) < 0.1
    assert [objects.moving[0] for objects in scans][-20:] == [True] * 20
    for name in ('background.png', 'foreground.png', 'tracks_plane.png', 'tracks_time.png'):
        assert (tmp_path / 'plots' / name).stat().st_size > 1000, name
    assert sorted(p.name for p in tmp_path.iterdir()) == ['plots', 'truth.csv', 'walk.bag']


@pytest.mark.parametrize('case, message', [
    ('missing', 'no such file'),
    ('not a bag', 'not a readable bag'),
    ('no topic', 'no topic /scan in the bag'),
    ('no folder', 'its folder does not exist'),
    ('moving robot', 'the robot moves; give reference poses'),
    ('no reference', 'no topic /reference_pose in the bag'),
])
def test_a_bad_input_is_one_line_and_status_2_and_no_csv(tmp_path, capsys, case, message):
    bag, output, topic, extra = tmp_path / 'in.bag', tmp_path / 'truth.csv', '/front_scan', []
    if case == 'not a bag':
        bag.write_text('hello\n')
    elif case != 'missing':
        write_scan_bag(bag, moving_robot=case == 'moving robot')
    if case == 'no topic':
        topic = '/scan'
    if case == 'no folder':
        output = tmp_path / 'nowhere' / 'truth.csv'
    if case == 'no reference':
        extra = ['--reference-topic', '/reference_pose']
    status, out, err = run_tool(tmp_path, capsys, '--input', bag, '--scan-topic', topic, '--output', output, *extra)
    assert status == 2
    assert err.count('\n') == 1 and err.startswith('make_ground_truth: ') and message in err, err
    assert 'Traceback' not in err
    assert not output.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.startswith('.truth.csv')]


def write_run_bag(path, moving_at):
    """A run of SCANS scans with one MOVING report at each scan index of ``moving_at``."""
    with rosbag.Bag(str(path), 'w') as bag:
        for index in range(SCANS):
            stamp = rospy.Time.from_sec(START + PERIOD * index)
            array = MovingObstacleArray()
            array.header.stamp, array.header.frame_id = stamp, 'odom'
            array.sensor_pose.orientation.w = 1.0
            if index in moving_at:
                report = MovingObstacle(id=3, state=2, observations=4, displacement=0.4)
                report.position.x = 2.0
                array.obstacles = [report]
            bag.write('/moving_obstacles', array, stamp)


def test_evaluate_counts_false_moving_against_a_header_only_csv(tmp_path, capsys):
    write_run_bag(tmp_path / 'run.bag', moving_at={3, 17, 30, 31})
    (tmp_path / 'nothing.csv').write_text('stamp,id,x,y,moving,beams\n')
    assert evaluate_main(['evaluate', '--run', str(tmp_path / 'run.bag'), '--ground-truth',
                          str(tmp_path / 'nothing.csv'), '--out', str(tmp_path / 'out'), '--no-plots']) == 0
    assert 'false MOVING per 1000 scans without motion: 100.0 (4 MOVING reports in 40 scans)' in capsys.readouterr().out
    metrics = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert metrics['detection']['static_scenes']['per_1000_scans'] == pytest.approx(100.0)
    assert any('no object at all' in note for note in metrics['notes'])


def test_scans_written_without_objects_count_as_scans_where_nothing_moves(tmp_path):
    write_run_bag(tmp_path / 'run.bag', moving_at={3, 30})
    lines = ['stamp,id,x,y,moving,beams']
    for index in range(SCANS):
        stamp = START + PERIOD * index
        lines.append('%.9f,1,2.0,0.0,1,9' % stamp if index >= 20 else '%.9f,,,,,' % stamp)
    (tmp_path / 'truth.csv').write_text('\n'.join(lines) + '\n')
    assert evaluate_main(['evaluate', '--run', str(tmp_path / 'run.bag'), '--ground-truth',
                          str(tmp_path / 'truth.csv'), '--out', str(tmp_path / 'out'), '--no-plots']) == 0
    detection = json.loads((tmp_path / 'out' / 'metrics.json').read_text())['detection']
    assert detection['static_scenes'] == {'settle_s': 0.5, 'static_scans': 20, 'false_moving': 1,
                                          'per_1000_scans': 50.0}
    loose = detection['precision_recall'][0]
    assert (loose['true_positives'], loose['false_positives'], loose['false_negatives']) == (1, 1, 19)
