"""replay_dataset --remap FROM:=TO renames topics (rospy.myargv() would drop those arguments as
ROS remappings), writing a bag as the README shows it."""
import subprocess

import rosbag
import rospy
from std_msgs.msg import String

from laser_moving_obstacles.datasets.replay_cli import split_own_remappings
from tool_runs import tool_command


def test_remap_values_are_kept_apart_from_ros_remappings():
    rest, remappings = split_own_remappings(
        ['replay_dataset', 'in.bag', '--remap', '/front_scan:=scan', '/odom:=wheels', '--rate', '2', '__name:=r'])
    assert remappings == ['/front_scan:=scan', '/odom:=wheels']
    assert rest == ['replay_dataset', 'in.bag', '--rate', '2', '__name:=r']


def test_a_converted_bag_has_the_remapped_topic(tmp_path):
    source = tmp_path / 'in.bag'
    with rosbag.Bag(str(source), 'w') as bag:
        for index in range(5):
            bag.write('/front_scan', String(data=str(index)), rospy.Time(10 + index))
            bag.write('/other', String(data=str(index)), rospy.Time(10 + index))
    converted = tmp_path / 'out.bag'
    completed = subprocess.run(tool_command('replay_dataset') + [
        str(source), '--topics', '/front_scan', '--remap', '/front_scan:=scan', '--output', str(converted)],
        capture_output=True, text=True, timeout=120)
    assert completed.returncode == 0, completed.stderr
    with rosbag.Bag(str(converted)) as bag:
        assert set(bag.get_type_and_topic_info().topics) == {'/scan'}
