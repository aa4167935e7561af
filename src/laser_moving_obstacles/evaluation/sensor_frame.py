"""Points between the fixed frame (world, map) and the frame of a sensor at a planar pose
(x, y, yaw)."""
import numpy as np


def world_to_sensor(points, sensor_pose):
    """Points (N x 2) of the world frame in the frame of a sensor at (x, y, yaw)."""
    x, y, yaw = sensor_pose
    c, s = np.cos(yaw), np.sin(yaw)
    offsets = np.asarray(points, dtype=float).reshape(-1, 2) - (x, y)
    return np.column_stack([c * offsets[:, 0] + s * offsets[:, 1], -s * offsets[:, 0] + c * offsets[:, 1]])


def sensor_to_world(points, sensor_pose):
    """Points (N x 2) of a sensor's frame at (x, y, yaw) in the world frame."""
    x, y, yaw = sensor_pose
    c, s = np.cos(yaw), np.sin(yaw)
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    return np.column_stack([x + c * points[:, 0] - s * points[:, 1], y + s * points[:, 0] + c * points[:, 1]])
