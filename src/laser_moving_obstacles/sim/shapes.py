"""Outlines of the world's shapes as ray-casting primitives in a local frame: segments (x0, y0,
x1, y1) and circles (x, y, radius)."""
import math

import numpy as np


def rotation(yaw):
    """2x2 rotation matrix."""
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s], [s, c]])


def polyline_segments(points, closed=False):
    """(N-1, 4) segments joining consecutive points (N, 2); closed adds the last-to-first one."""
    points = np.asarray(points, dtype=float)
    if closed:
        points = np.vstack([points, points[:1]])
    return np.hstack([points[:-1], points[1:]])


def box_corners(center, size, yaw):
    """(4, 2) corners of a rectangle of size (length along yaw, width), counter-clockwise."""
    half_x, half_y = 0.5 * size[0], 0.5 * size[1]
    local = np.array([[half_x, half_y], [-half_x, half_y], [-half_x, -half_y], [half_x, -half_y]])
    return local @ rotation(yaw).T + np.asarray(center, dtype=float)


def box_segments(center, size, yaw):
    """(4, 4) sides of a rectangle."""
    return polyline_segments(box_corners(center, size, yaw), closed=True)


def leg_circles(center, size, yaw, leg_radius, inset):
    """(4, 3) legs of a table or chair: circles at the corners of its footprint, inset (m) from
    the edges."""
    inner = (max(size[0] - 2 * inset - 2 * leg_radius, 0.0), max(size[1] - 2 * inset - 2 * leg_radius, 0.0))
    corners = box_corners(center, inner, yaw)
    return np.hstack([corners, np.full((4, 1), leg_radius)])
