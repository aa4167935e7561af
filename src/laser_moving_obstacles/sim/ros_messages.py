"""ROS messages of a simulated scan: LaserScan (noisy and ideal), wheel odometry (TF and
nav_msgs/Odometry), ground-truth pose and ground-truth obstacles."""
from dataclasses import dataclass

import rospy
from geometry_msgs.msg import Point, Vector3
from laser_moving_obstacles.msg import MovingObstacle, MovingObstacleArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from laser_moving_obstacles.ros_output import planar_pose, planar_transform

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
        self._tf = TFMessage()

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
        truth = frame.objects
        message = MovingObstacleArray()
        message.header.stamp = stamp
        message.header.frame_id = self.frames.world
        message.sensor_pose = planar_pose(*frame.sensor_pose)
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
        self._tf.transforms = [planar_transform(stamp, self.frames.odom, self.frames.base, *frame.odom_pose)]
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
