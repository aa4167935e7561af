"""What the simulator and the dataset tools write for ROS, built one way for both: planar poses as
quaternions, poses and transforms, absolute topic names, and bags (static TF as a latched
connection, so ``rosbag play`` latches it too)."""
import math

import rosbag
from geometry_msgs.msg import Point, Pose, Quaternion, TransformStamped, Vector3

STATIC_TF_TOPIC = '/tf_static'

def absolute_name(name):
    """A topic name with its leading slash."""
    return name if name.startswith('/') else '/' + name


def yaw_quaternion(yaw):
    """geometry_msgs/Quaternion of a rotation by ``yaw`` (rad) about z."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def planar_pose(x, y, yaw):
    """geometry_msgs/Pose at (x, y) on the ground plane, heading ``yaw``."""
    return Pose(Point(float(x), float(y), 0.0), yaw_quaternion(float(yaw)))


def planar_transform(stamp, parent, child, x, y, yaw, height=0.0):
    """geometry_msgs/TransformStamped of ``child`` at (x, y, height) in ``parent``, heading ``yaw``;
    ``stamp`` is a rospy.Time."""
    transform = TransformStamped()
    transform.header.stamp = stamp
    transform.header.frame_id = parent
    transform.child_frame_id = child
    transform.transform.translation = Vector3(float(x), float(y), float(height))
    transform.transform.rotation = yaw_quaternion(float(yaw))
    return transform


def latched_header(topic, message):
    """Connection header of a latched topic (rosbag needs the full header once one is given)."""
    return {'topic': topic, 'type': message._type, 'md5sum': message._md5sum,
            'message_definition': message._full_text, 'latching': '1'}


def write_messages(path, messages, latched_topics=(STATIC_TF_TOPIC,), compression=rosbag.Compression.NONE):
    """Writes (topic, message, stamp) of ``messages`` to a new bag at ``path``, each message written
    before the next is asked for (a producer may reuse them). Topics in ``latched_topics`` are
    latched connections. Returns the number of messages per topic."""
    counts = {}
    with rosbag.Bag(str(path), 'w', compression=compression) as bag:
        for topic, message, stamp in messages:
            header = latched_header(topic, message) if topic in latched_topics else None
            bag.write(topic, message, stamp, connection_header=header)
            counts[topic] = counts.get(topic, 0) + 1
    return counts
