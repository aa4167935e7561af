"""Map-frame poses of a scanner at each of its scans, from the reference poses of the robot in a
bag (geometry_msgs/PoseStamped or nav_msgs/Odometry) and the scanner's mounting on /tf_static."""
import numpy as np

from .loaders import bag_topics, read_bag_topics, trajectory_from_messages, yaw_of
from .sensor_frame import sensor_to_world
from .trajectory import associate, Trajectory

STATIC_TF_TOPIC = '/tf_static'


def laser_mounting(path, laser_frame):
    """(x, y, yaw) of ``laser_frame`` in its parent frame on /tf_static, or None when the bag
    has no such transform (then the reference poses are taken as the scanner's own)."""
    if STATIC_TF_TOPIC not in bag_topics(path):
        return None
    for message in read_bag_topics(path, [STATIC_TF_TOPIC])[STATIC_TF_TOPIC]:
        for transform in message.transforms:
            if transform.child_frame_id.lstrip('/') == laser_frame.lstrip('/'):
                t = transform.transform
                return t.translation.x, t.translation.y, yaw_of(t.rotation)
    return None


def mounted(trajectory, mounting):
    """The trajectory of a scanner mounted at ``mounting`` (x, y, yaw) on the robot."""
    if mounting is None:
        return trajectory
    x, y, yaw = mounting
    xy = np.array([sensor_to_world([[x, y]], pose)[0] for pose in
                   zip(trajectory.xy[:, 0], trajectory.xy[:, 1], trajectory.yaw)]).reshape(-1, 2)
    return Trajectory(trajectory.stamps, xy, trajectory.yaw + yaw)


def scan_poses(path, series, reference_topic, max_time_difference=0.05):
    """(indices of the scans of ``series`` with a reference pose within ``max_time_difference``
    s, their scanner poses (x, y, yaw) in the reference frame, notes)."""
    if reference_topic not in bag_topics(path):
        raise ValueError('no topic %s in the bag' % reference_topic)
    messages = read_bag_topics(path, [reference_topic])[reference_topic]
    mounting = laser_mounting(path, series.frame_id)
    robot = trajectory_from_messages(messages)
    scanner = mounted(robot, mounting)
    scans = Trajectory(series.stamps, np.zeros((len(series), 2)), np.zeros(len(series)))
    scan_indices, pose_indices = associate(scans, scanner, max_time_difference)
    notes = ['%s mounted at (%.3f m, %.3f m, %.1f deg) on the robot (/tf_static)'
             % ((series.frame_id,) + tuple(mounting[:2]) + (np.degrees(mounting[2]),))
             if mounting else 'no /tf_static transform to %s: the reference poses are the scanner\'s' % series.frame_id]
    if len(scan_indices) < len(series):
        notes.append('%d of %d scans have no reference pose within %.3f s and are left out'
                     % (len(series) - len(scan_indices), len(series), max_time_difference))
    poses = [(scanner.xy[j, 0], scanner.xy[j, 1], scanner.yaw[j]) for j in pose_indices]
    return scan_indices, poses, notes
