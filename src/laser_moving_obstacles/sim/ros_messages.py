"""ROS messages of a simulated scan: LaserScan (noisy and ideal), wheel odometry (TF and
nav_msgs/Odometry), ground-truth pose and ground-truth obstacles."""
from dataclasses import dataclass
import math

import rospy
from geometry_msgs.msg import Point, Pose, Quaternion, TransformStamped, Vector3
from laser_moving_obstacles.msg import MovingObstacle, MovingObstacleArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from .stamps import split_time

# topic names (relative, remappable)
SCAN_TOPIC = 'scan'
IDEAL_SCAN_TOPIC = 'scan_ideal'
ODOM_TOPIC = 'odom'
GROUND_TRUTH_POSE_TOPIC = 'ground_truth/pose'
GROUND_TRUTH_OBSTACLES_TOPIC = 'ground_truth/obstacles'
TOPIC_TYPES = {'/tf': TFMessage, ODOM_TOPIC: Odometry, GROUND_TRUTH_POSE_TOPIC: Odometry,
               GROUND_TRUTH_OBSTACLES_TOPIC: MovingObstacleArray, SCAN_TOPIC: LaserScan,
               IDEAL_SCAN_TOPIC: LaserScan}


@dataclass
class FrameNames:
    """TF frame ids (no leading slash)."""
    world: str = 'world'
    odom: str = 'odom'
    base: str = 'base_link'
    laser: str = 'laser'


def ros_time(seconds):
    """rospy.Time of seconds, rounded to the nanosecond."""
    return rospy.Time(*split_time(seconds))


def quaternion(yaw):
    """geometry_msgs/Quaternion of a rotation about z."""
    return Quaternion(0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))


def pose_message(pose):
    """geometry_msgs/Pose of a planar pose (x, y, yaw)."""
    return Pose(Point(float(pose[0]), float(pose[1]), 0.0), quaternion(float(pose[2])))


def transform(stamp, parent, child, pose):
    """geometry_msgs/TransformStamped of the planar pose of child in parent."""
    message = TransformStamped()
    message.header.stamp = stamp
    message.header.frame_id = parent
    message.child_frame_id = child
    message.transform.translation = Vector3(float(pose[0]), float(pose[1]), 0.0)
    message.transform.rotation = quaternion(float(pose[2]))
    return message


def _set_pose(pose_field, pose):
    pose_field.position.x = float(pose[0])
    pose_field.position.y = float(pose[1])
    pose_field.orientation.z = math.sin(0.5 * float(pose[2]))
    pose_field.orientation.w = math.cos(0.5 * float(pose[2]))


def _odometry(parent, child):
    message = Odometry()
    message.header.frame_id = parent
    message.child_frame_id = child
    return message


def _update_odometry(message, stamp, pose, velocity):
    """Sets stamp, planar pose and velocity (forward m/s, turn rad/s in the child frame)."""
    message.header.stamp = stamp
    _set_pose(message.pose.pose, pose)
    message.twist.twist.linear.x = float(velocity[0])
    message.twist.twist.angular.z = float(velocity[1])
    return message


class MessageFactory:
    """Builds the messages of each SimFrame; stamps are time_origin + scenario time. The scan,
    odometry and TF messages are reused from call to call: publish or serialise them before
    asking for the next frame's."""

    def __init__(self, scanner, frames=None, time_origin=1.0):
        self.scanner = scanner
        self.frames = frames or FrameNames()
        self.time_origin = time_origin
        f = self.frames
        self._scan = self._empty_scan()
        self._ideal_scan = self._empty_scan()
        self._odom = _odometry(f.odom, f.base)
        self._true_pose = _odometry(f.world, f.base)
        self._tf = TFMessage([transform(rospy.Time(), f.odom, f.base, (0.0, 0.0, 0.0))])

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
        """tf2_msgs/TFMessage with base -> laser at the nominal mounting (x, y, yaw)."""
        return TFMessage([transform(self.stamp(frame), self.frames.base, self.frames.laser, mount)])

    def ground_truth_obstacles(self, stamp, frame):
        truth = frame.objects
        message = MovingObstacleArray()
        message.header.stamp = stamp
        message.header.frame_id = self.frames.world
        message.sensor_pose = pose_message(frame.sensor_pose)
        obstacles = []
        for k in range(len(truth.ids)):
            obstacle = MovingObstacle()
            obstacle.id = int(truth.ids[k])
            obstacle.state = MovingObstacle.MOVING if truth.moving[k] else MovingObstacle.STATIC
            obstacle.reason = MovingObstacle.REASON_DISPLACEMENT  # the state of its own motion
            obstacle.confidence = 1.0
            obstacle.position = Point(float(truth.positions[k, 0]), float(truth.positions[k, 1]), 0.0)
            obstacle.velocity = Vector3(float(truth.velocities[k, 0]), float(truth.velocities[k, 1]), 0.0)
            obstacle.velocity_covariance = [0.0] * 4
            obstacle.outline = [Point(float(x), float(y), 0.0) for x, y in truth.outlines[k]]
            obstacle.observations = int(truth.beams[k])
            obstacle.displacement = float(truth.displacements[k])
            obstacle.first_seen = ros_time(self.time_origin + float(truth.first_seen[k]))
            obstacles.append(obstacle)
        message.obstacles = obstacles
        return message

    def messages(self, frame, with_ground_truth_obstacles=True):
        """[(topic, message)] of one frame, in publishing order (ground_truth/obstacles left out
        if not with_ground_truth_obstacles)."""
        stamp = self.stamp(frame)
        odom_to_base = self._tf.transforms[0]
        odom_to_base.header.stamp = stamp
        odom_to_base.transform.translation.x = float(frame.odom_pose[0])
        odom_to_base.transform.translation.y = float(frame.odom_pose[1])
        odom_to_base.transform.rotation = quaternion(float(frame.odom_pose[2]))
        messages = [
            ('/tf', self._tf),
            (ODOM_TOPIC, _update_odometry(self._odom, stamp, frame.odom_pose, frame.odom_velocity)),
            (GROUND_TRUTH_POSE_TOPIC, _update_odometry(self._true_pose, stamp, frame.robot_pose,
                                                       frame.robot_velocity))]
        if with_ground_truth_obstacles:
            messages.append((GROUND_TRUTH_OBSTACLES_TOPIC, self.ground_truth_obstacles(stamp, frame)))
        for topic, message, ranges in ((SCAN_TOPIC, self._scan, frame.ranges),
                                       (IDEAL_SCAN_TOPIC, self._ideal_scan, frame.ideal_ranges)):
            message.header.stamp = stamp
            message.ranges = ranges.tolist()
            messages.append((topic, message))
        return messages
