"""process_bag on a bag with two scanners: it says which topic it read and which others the bag
has; --scan-topic repeated and --all-scan-topics run one pipeline per topic, each writing its
outputs under its topic's name, and a topic the bag lacks is an error."""
import math
import subprocess

import pytest
import rosbag
import rospy
from sensor_msgs.msg import LaserScan

from tool_runs import tool_command

SCANS = 40
TOPICS = ('/front_scan', '/rear_scan')


def room_scan(stamp, frame):
    """A 270-degree scan of a 4 m x 6 m room from its middle."""
    scan = LaserScan()
    scan.header.stamp = stamp
    scan.header.frame_id = frame
    scan.angle_min, scan.angle_increment = -2.356, math.radians(0.5)
    scan.angle_max = scan.angle_min + 540 * scan.angle_increment
    scan.range_min, scan.range_max = 0.05, 30.0
    for beam in range(541):
        angle = scan.angle_min + beam * scan.angle_increment
        c, s = math.cos(angle), math.sin(angle)
        scan.ranges.append(min(3.0 / abs(c) if abs(c) > 1e-9 else 1e9, 2.0 / abs(s) if abs(s) > 1e-9 else 1e9))
    return scan


@pytest.fixture(scope='module')
def two_scanner_bag(tmp_path_factory):
    path = tmp_path_factory.mktemp('bags') / 'two_scanners.bag'
    with rosbag.Bag(str(path), 'w') as bag:
        for index in range(SCANS):
            stamp = rospy.Time(100.0 + 0.1 * index)
            for topic in TOPICS:
                bag.write(topic, room_scan(stamp + rospy.Duration(0.05 * TOPICS.index(topic)), topic.strip('/')),
                          stamp)
    return path


def run(bag, out, *arguments):
    return subprocess.run(tool_command('process_bag') + ['--input', str(bag), '--output', str(out)] + list(arguments),
                          capture_output=True, text=True, timeout=120)


def output_topics(path):
    with rosbag.Bag(str(path)) as bag:
        return {topic: info.message_count for topic, info in bag.get_type_and_topic_info().topics.items()}


def test_one_topic_by_default_and_the_others_named(two_scanner_bag, tmp_path):
    completed = run(two_scanner_bag, tmp_path / 'out.bag')
    assert completed.returncode == 0, completed.stderr
    assert 'reading /front_scan; the bag also has /rear_scan' in completed.stderr
    assert output_topics(tmp_path / 'out.bag') == {'/moving_obstacles': SCANS, '/laser_odom': SCANS}


@pytest.mark.parametrize('choice', [['--all-scan-topics'], ['--scan-topic', '/front_scan', '--scan-topic', '/rear_scan']])
def test_each_topic_through_its_own_pipeline(two_scanner_bag, tmp_path, choice):
    completed = run(two_scanner_bag, tmp_path / 'out.bag', *choice)
    assert completed.returncode == 0, completed.stderr
    assert 'the bag also has' not in completed.stderr
    assert output_topics(tmp_path / 'out.bag') == {
        topic + suffix: SCANS for topic in TOPICS for suffix in ('/moving_obstacles', '/laser_odom')}
    summaries = [line for line in completed.stdout.splitlines() if ' scans/s' in line]
    assert sorted(line.split(':')[0] for line in summaries) == sorted(TOPICS)


def test_a_topic_the_bag_lacks(two_scanner_bag, tmp_path):
    completed = run(two_scanner_bag, tmp_path / 'out.bag', '--scan-topic', '/side_scan')
    assert completed.returncode == 2
    assert 'no scan processed on /side_scan' in completed.stderr
    assert not (tmp_path / 'out.bag').exists()
