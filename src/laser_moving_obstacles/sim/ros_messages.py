"""ROS messages of a simulated scan: LaserScan (noisy and ideal), wheel odometry (TF and
nav_msgs/Odometry), ground-truth pose and ground-truth obstacles."""
from dataclasses import dataclass

from laser_moving_obstacles.msg import GroundTruthObjectArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from laser_moving_obstacles.ros_output import planar_pose, planar_transform

from .ground_truth_messages import GroundTruthMessages
from .stamps import ros_time

# topic names (relative, remappable)
SCAN_TOPIC = 'scan'
IDEAL_SCAN_TOPIC = 'scan_ideal'
ODOM_TOPIC = 'odom'
GROUND_TRUTH_POSE_TOPIC = 'ground_truth/pose'
GROUND_TRUTH_OBSTACLES_TOPIC = 'ground_truth/obstacles'
TOPIC_TYPES = {'/tf': TFMessage, ODOM_TOPIC: Odometry, GROUND_TRUTH_POSE_TOPIC: Odometry,
               GROUND_TRUTH_OBSTACLES_TOPIC: GroundTruthObjectArray, SCAN_TOPIC: LaserScan,
               IDEAL_SCAN_TOPIC: LaserScan}


@dataclass
class FrameNames:
    """TF frame ids (no leading slash)."""
    world: str = 'world'
    odom: str = 'odom'
    base: str = 'base_link'
    laser: str = 'laser'


def _odometry(parent, child):
    message = Odometry()
    message.header.frame_id = parent
    message.child_frame_id = child
    return message


def _update_odometry(message, stamp, pose, velocity):
    """Sets stamp, planar pose and velocity (forward m/s, turn rad/s in the child frame)."""
    message.header.stamp = stamp
    message.pose.pose = planar_pose(*pose)
    message.twist.twist.linear.x = float(velocity[0])
    message.twist.twist.angular.z = float(velocity[1])
    return message


class MessageFactory:
    """Builds the messages of each SimFrame; stamps are time_origin + scenario time. The scan,
    odometry, TF and ground-truth messages are reused from call to call: publish or serialise them
    before asking for the next frame's. The first `static_count` objects of every frame are the
    world's static objects (their ground truth is built once)."""

    def __init__(self, scanner, frames=None, time_origin=1.0, static_count=0):
        self.scanner = scanner
        self.frames = frames or FrameNames()
        self.time_origin = time_origin
        f = self.frames
        self._scan = self._empty_scan()
        self._ideal_scan = self._empty_scan()
        self._odom = _odometry(f.odom, f.base)
        self._true_pose = _odometry(f.world, f.base)
        self._tf = TFMessage()
        self._ground_truth = GroundTruthMessages(f.world, time_origin, static_count)

    def stamp(self, frame):
        return ros_time(self.time_origin + frame.stamp)

    def _empty_scan(self):
        s = self.scanner
        message = LaserScan()
        message.header.frame_id = self.frames.laser
        message.angle_min = s.angle_min
        message.angle_max = s.angle_max
        message.angle_increment = s.angle_increment
        message.time_increment = s.time_increment
        message.scan_time = s.scan_time
        message.range_min = s.range_min
        message.range_max = s.range_max
        return message

    def static_transforms(self, frame, mount):
        """tf2_msgs/TFMessage with base -> laser at the nominal mounting (a SensorMount)."""
        return TFMessage([planar_transform(self.stamp(frame), self.frames.base, self.frames.laser,
                                           mount.x, mount.y, mount.yaw)])

    def ground_truth_obstacles(self, stamp, frame):
        """The frame's GroundTruthObjectArray (reused: see GroundTruthMessages)."""
        return self._ground_truth.message(stamp, frame)

    def messages(self, frame):
        """[(topic, message)] of one frame, in publishing order."""
        stamp = self.stamp(frame)
        self._tf.transforms = [planar_transform(stamp, self.frames.odom, self.frames.base, *frame.odom_pose)]
        messages = [
            ('/tf', self._tf),
            (ODOM_TOPIC, _update_odometry(self._odom, stamp, frame.odom_pose, frame.odom_velocity)),
            (GROUND_TRUTH_POSE_TOPIC, _update_odometry(self._true_pose, stamp, frame.robot_pose,
                                                       frame.robot_velocity))]
        messages.append((GROUND_TRUTH_OBSTACLES_TOPIC, self.ground_truth_obstacles(stamp, frame)))
        for topic, message, ranges in ((SCAN_TOPIC, self._scan, frame.ranges),
                                       (IDEAL_SCAN_TOPIC, self._ideal_scan, frame.ideal_ranges)):
            message.header.stamp = stamp
            message.ranges = ranges.tolist()
            messages.append((topic, message))
        return messages
