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


def odometry_message(stamp, parent, child, pose, velocity):
    """nav_msgs/Odometry; velocity (forward m/s, turn rad/s) in the child frame."""
    message = Odometry()
    message.header.stamp = stamp
    message.header.frame_id = parent
    message.child_frame_id = child
    message.pose.pose = pose_message(pose)
    message.twist.twist.linear.x = float(velocity[0])
    message.twist.twist.angular.z = float(velocity[1])
    return message


class MessageFactory:
    """Builds the messages of each SimFrame; stamps are time_origin + scenario time."""

    def __init__(self, scanner, frames=None, time_origin=1.0):
        self.scanner = scanner
        self.frames = frames or FrameNames()
        self.time_origin = time_origin

    def stamp(self, frame):
        return ros_time(self.time_origin + frame.stamp)

    def laser_scan(self, stamp, ranges):
        s = self.scanner
        message = LaserScan()
        message.header.stamp = stamp
        message.header.frame_id = self.frames.laser
        message.angle_min = s.angle_min
        message.angle_max = s.angle_max
        message.angle_increment = s.angle_increment
        message.time_increment = s.time_increment
        message.scan_time = s.scan_time
        message.range_min = s.range_min
        message.range_max = s.range_max
        message.ranges = ranges.tolist()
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
        f = self.frames
        messages = [
            ('/tf', TFMessage([transform(stamp, f.odom, f.base, frame.odom_pose)])),
            (ODOM_TOPIC, odometry_message(stamp, f.odom, f.base, frame.odom_pose, frame.odom_velocity)),
            (GROUND_TRUTH_POSE_TOPIC, odometry_message(stamp, f.world, f.base, frame.robot_pose,
                                                       frame.robot_velocity))]
        if with_ground_truth_obstacles:
            messages.append((GROUND_TRUTH_OBSTACLES_TOPIC, self.ground_truth_obstacles(stamp, frame)))
        messages.append((SCAN_TOPIC, self.laser_scan(stamp, frame.ranges)))
        messages.append((IDEAL_SCAN_TOPIC, self.laser_scan(stamp, frame.ideal_ranges)))
        return messages
