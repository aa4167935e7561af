"""ROS messages of a ``LaserLog``: what a log looks like once replayed.

Topics (as written to a bag; relative when played live): ``scan`` (and ``scan_rear``)
sensor_msgs/LaserScan, ``odom`` nav_msgs/Odometry with TF odom -> base_link on ``/tf``, the laser
mountings base_link -> laser on ``/tf_static`` (latched), and ``reference_pose``
geometry_msgs/PoseStamped in ``map`` when the log has reference poses.
"""
import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from laser_moving_obstacles.ros_output import STATIC_TF_TOPIC, planar_pose, planar_transform

ODOM_FRAME = 'odom'
BASE_FRAME = 'base_link'
REFERENCE_FRAME = 'map'


def _with_header(message, seq, stamp, frame_id):
    """``message`` with its header set (stamp in seconds)."""
    message.header.seq = seq
    message.header.stamp = rospy.Time.from_sec(stamp)
    message.header.frame_id = frame_id
    return message


def scan_message(record, seq=0):
    message = _with_header(LaserScan(), seq, record.stamp, record.frame_id)
    message.angle_min = record.angle_min
    message.angle_increment = record.angle_increment
    message.angle_max = record.angle_min + record.angle_increment * (len(record.ranges) - 1)
    message.range_min = record.range_min
    message.range_max = record.range_max
    message.ranges = record.ranges.tolist()
    return message


def odometry_message(pose, seq=0):
    message = _with_header(Odometry(), seq, pose.stamp, ODOM_FRAME)
    message.child_frame_id = BASE_FRAME
    message.pose.pose = planar_pose(pose.x, pose.y, pose.yaw)
    return message


def reference_message(pose, seq=0):
    message = _with_header(PoseStamped(), seq, pose.stamp, REFERENCE_FRAME)
    message.pose = planar_pose(pose.x, pose.y, pose.yaw)
    return message


def static_transforms(log):
    """One base_link -> laser transform per laser frame (its first mounting in the log)."""
    mountings = {}
    for scan in log.scans:
        mountings.setdefault(scan.frame_id, scan)
    return TFMessage(transforms=[
        planar_transform(rospy.Time.from_sec(scan.stamp), BASE_FRAME, frame, *scan.sensor_offset,
                         height=scan.sensor_height)
        for frame, scan in sorted(mountings.items())])


def log_messages(log):
    """(topic, message, stamp) of a log in time order; the static TF comes first."""
    if log.scans:
        yield STATIC_TF_TOPIC, static_transforms(log), rospy.Time.from_sec(log.scans[0].stamp)
    events = [(scan.stamp, 0, index) for index, scan in enumerate(log.scans)]
    events += [(pose.stamp, 1, index) for index, pose in enumerate(log.odometry)]
    events += [(pose.stamp, 2, index) for index, pose in enumerate(log.reference)]
    events.sort()
    for stamp, kind, index in events:
        time = rospy.Time.from_sec(stamp)
        if kind == 0:
            yield '/' + log.scans[index].topic, scan_message(log.scans[index], index), time
        elif kind == 1:
            pose = log.odometry[index]
            # TF before odom, so a consumer of odom finds the transform already there.
            yield '/tf', TFMessage(transforms=[planar_transform(
                time, ODOM_FRAME, BASE_FRAME, pose.x, pose.y, pose.yaw)]), time
            yield '/odom', odometry_message(pose, index), time
        else:
            yield '/reference_pose', reference_message(log.reference[index], index), time
