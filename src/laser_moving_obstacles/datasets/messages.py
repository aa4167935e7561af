"""ROS messages of a ``LaserLog``: what a log looks like once replayed.

Topics (as written to a bag; relative when played live): ``scan`` (and ``scan_rear``)
sensor_msgs/LaserScan, ``odom`` nav_msgs/Odometry with TF odom -> base_link on ``/tf``, the laser
mountings base_link -> laser on ``/tf_static`` (latched), and ``reference_pose``
geometry_msgs/PoseStamped in ``map`` when the log has reference poses.
"""
import math

import rospy
from geometry_msgs.msg import PoseStamped, Quaternion, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

ODOM_FRAME = 'odom'
BASE_FRAME = 'base_link'
REFERENCE_FRAME = 'map'
STATIC_TF_TOPIC = '/tf_static'


def yaw_quaternion(yaw):
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def scan_message(record, seq=0):
    message = LaserScan()
    message.header.seq = seq
    message.header.stamp = rospy.Time.from_sec(record.stamp)
    message.header.frame_id = record.frame_id
    message.angle_min = record.angle_min
    message.angle_increment = record.angle_increment
    message.angle_max = record.angle_min + record.angle_increment * (len(record.ranges) - 1)
    message.range_min = record.range_min
    message.range_max = record.range_max
    message.ranges = record.ranges.tolist()
    return message


def transform_message(stamp, parent, child, x, y, yaw, z=0.0):
    transform = TransformStamped()
    transform.header.stamp = rospy.Time.from_sec(stamp)
    transform.header.frame_id = parent
    transform.child_frame_id = child
    transform.transform.translation.x = x
    transform.transform.translation.y = y
    transform.transform.translation.z = z
    transform.transform.rotation = yaw_quaternion(yaw)
    return transform


def odometry_message(pose, seq=0):
    message = Odometry()
    message.header.seq = seq
    message.header.stamp = rospy.Time.from_sec(pose.stamp)
    message.header.frame_id = ODOM_FRAME
    message.child_frame_id = BASE_FRAME
    message.pose.pose.position.x = pose.x
    message.pose.pose.position.y = pose.y
    message.pose.pose.orientation = yaw_quaternion(pose.yaw)
    return message


def reference_message(pose, seq=0):
    message = PoseStamped()
    message.header.seq = seq
    message.header.stamp = rospy.Time.from_sec(pose.stamp)
    message.header.frame_id = REFERENCE_FRAME
    message.pose.position.x = pose.x
    message.pose.position.y = pose.y
    message.pose.orientation = yaw_quaternion(pose.yaw)
    return message


def static_transforms(log):
    """One base_link -> laser transform per laser frame (its first mounting in the log)."""
    mountings = {}
    for scan in log.scans:
        mountings.setdefault(scan.frame_id, scan)
    return TFMessage(transforms=[
        transform_message(scan.stamp, BASE_FRAME, frame, scan.sensor_offset[0],
                          scan.sensor_offset[1], scan.sensor_offset[2], scan.sensor_height)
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
            yield '/tf', TFMessage(transforms=[transform_message(
                pose.stamp, ODOM_FRAME, BASE_FRAME, pose.x, pose.y, pose.yaw)]), time
            yield '/odom', odometry_message(pose, index), time
        else:
            yield '/reference_pose', reference_message(log.reference[index], index), time
