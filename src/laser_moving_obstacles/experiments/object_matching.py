"""Which true static object a detected outline belongs to: the object whose shapes (segments and
circles of the simulator's world) lie nearest to the outline's vertices."""
import numpy as np

DEFAULT_MATCH_DISTANCE = 0.10   # m, mean vertex distance above which an outline belongs to nothing


def distance_to_segments(points, segments):
    """m, distance of each point (N x 2) to the nearest of the segments (S x 4: x0 y0 x1 y1)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    segments = np.asarray(segments, dtype=float).reshape(-1, 4)
    if len(segments) == 0:
        return np.full(len(points), np.inf)
    start, end = segments[:, :2], segments[:, 2:]
    direction = end - start
    length_squared = np.maximum(np.sum(direction ** 2, axis=1), 1e-18)
    offsets = points[:, None, :] - start[None, :, :]
    along = np.clip(np.sum(offsets * direction[None], axis=2) / length_squared, 0.0, 1.0)
    nearest = start[None] + along[..., None] * direction[None]
    return np.min(np.linalg.norm(points[:, None, :] - nearest, axis=2), axis=1)


def distance_to_circles(points, circles):
    """m, distance of each point (N x 2) to the nearest circle outline (C x 3: x y radius)."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    circles = np.asarray(circles, dtype=float).reshape(-1, 3)
    if len(circles) == 0:
        return np.full(len(points), np.inf)
    centre_distance = np.linalg.norm(points[:, None, :] - circles[None, :, :2], axis=2)
    return np.min(np.abs(centre_distance - circles[None, :, 2]), axis=1)


def distance_to_object(points, static_object):
    """m, distance of each point to a simulator StaticObject's surface."""
    return np.minimum(distance_to_segments(points, static_object.segments),
                      distance_to_circles(points, static_object.circles))


def true_object_of(outline_world, static_objects, max_distance=DEFAULT_MATCH_DISTANCE):
    """Id of the static object nearest to the outline (world frame, N x 2) by the mean distance of
    its vertices, or None when even the nearest is farther than max_distance (m)."""
    if len(outline_world) == 0 or not static_objects:
        return None
    means = [float(np.mean(distance_to_object(outline_world, o))) for o in static_objects]
    best = int(np.argmin(means))
    return static_objects[best].id if means[best] <= max_distance else None
