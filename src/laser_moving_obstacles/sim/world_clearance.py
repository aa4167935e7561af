"""Where moving obstacles touch static shapes: a person's leg through a pillar or a box sliding
through a table cannot happen, and the scan then shows the two merged into one object."""
from dataclasses import dataclass

import numpy as np

SOLID_KINDS = ('box',)  # kinds whose segments close around matter (a closed wall encloses a room)
JOIN_GAP = 1.0          # s, contacts of a pair less apart are one (legs passing chair legs)


@dataclass
class Collision:
    """A span of sampled times in which a moving obstacle comes within the margin of a static
    object."""
    moving_id: int
    moving_kind: str
    static_id: int
    static_kind: str
    first_time: float  # s, first sampled time of the contact
    last_time: float   # s, last sampled time of the contact
    clearance: float   # m, least distance between their surfaces; negative: overlap depth


def moving_obstacle_collisions(world, step=0.05, margin=0.0):
    """Collisions of the world's moving obstacles with its static objects, sampled at most step s
    apart from 0 to world.duration, while each obstacle exists; one per span of samples in which the
    clearance is at most margin (m; touching counts), spans less than JOIN_GAP apart joined, so
    a looping obstacle gives one per lap. Moving obstacles are not checked against each other.

    The clearance is the distance between the surfaces: from a circle (leg, pillar, furniture leg)
    the distance of its centre to segments or to the other circle's centre, minus the radii; a
    centre or an outline corner inside a box counts negative, so a leg or box inside a box is
    found. Crossing segments give 0, their depth is not measured, and two outlines that cross
    without a corner inside the other (a plus sign) report 0 as well. A wall encloses nothing,
    so a circle or box wholly between a closed wall's sides is clear of it.
    """
    count = max(int(np.ceil(world.duration / step)), 1) + 1
    times = np.linspace(0.0, world.duration, count)
    collisions = []
    for moving in world.moving_objects:
        circles, segments = _placed_primitives(moving.obstacle, times)
        low, high = _bounds(circles, segments)
        exists = moving.obstacle.path.exists(times)
        for static in world.static_objects:
            static_low, static_high = _bounds(static.circles[None], static.segments[None])
            # the shapes come within the margin only where their bounding boxes do
            gap = np.max(np.maximum(static_low - high, low - static_high), axis=1)
            near = np.flatnonzero(exists & (gap <= margin))
            clearance = np.full(len(times), np.inf)
            clearance[near] = _clearance(circles[near], segments[near], moving.kind in SOLID_KINDS, static)
            contact = clearance <= margin
            for first, last in _runs(contact, int(round(JOIN_GAP / step))):
                collisions.append(Collision(moving.id, moving.kind, static.id, static.kind,
                                            float(times[first]), float(times[last]),
                                            float(clearance[first:last + 1].min())))
    return collisions


def describe_collision(collision):
    """One line for a warning, e.g. 'person 17 overlaps cylinder 16 from 11.20 to 11.60 s
    (0.14 m deep)'."""
    c = collision
    if c.clearance < 0.0:
        depth = '%.2f m deep' % -c.clearance
    else:
        depth = '%.2f m apart' % c.clearance if c.clearance > 0.0 else 'touching'
    return '%s %d overlaps %s %d from %.2f to %.2f s (%s)' % (
        c.moving_kind, c.moving_id, c.static_kind, c.static_id, c.first_time, c.last_time, depth)


def _placed_primitives(obstacle, times):
    """The obstacle's circles (T, C, 3) and segments (T, S, 4) in the world at the times."""
    poses = obstacle.body_poses(obstacle.path.state(times))          # (N, T, 3)
    circles, segments = [], []
    for (body_segments, body_circles), pose in zip(obstacle.body_primitives(), poses):
        centres = _placed(np.asarray(body_circles)[:, :2], pose)
        radii = np.broadcast_to(np.asarray(body_circles)[:, 2], centres.shape[:2])
        circles.append(np.concatenate([centres, radii[..., None]], axis=-1))
        body_segments = np.asarray(body_segments)
        segments.append(np.concatenate([_placed(body_segments[:, :2], pose),
                                        _placed(body_segments[:, 2:], pose)], axis=-1))
    return np.concatenate(circles, axis=1), np.concatenate(segments, axis=1)


def _placed(points, poses):
    """(T, P, 2) body-frame points (P, 2) at poses (T, 3)."""
    c, s = np.cos(poses[:, 2:]), np.sin(poses[:, 2:])
    x, y = points[:, 0], points[:, 1]
    return np.stack([c * x - s * y + poses[:, :1], s * x + c * y + poses[:, 1:2]], axis=-1)


def _bounds(circles, segments):
    """(T, 2) lower and (T, 2) upper corners of the bounding boxes of circles (T, C, 3) and
    segments (T, S, 4)."""
    radii = circles[..., 2:]
    low = np.concatenate([circles[..., :2] - radii, segments[..., :2], segments[..., 2:]], axis=1)
    high = np.concatenate([circles[..., :2] + radii, segments[..., :2], segments[..., 2:]], axis=1)
    return low.min(axis=1), high.max(axis=1)


def _clearance(circles, segments, solid, static):
    """(T,) m, least distance between the surfaces of a moving obstacle (circles (T, C, 3),
    segments (T, S, 4), solid: a closed outline) and a static object."""
    static_solid = static.kind in SOLID_KINDS
    parts = [np.full(len(circles), np.inf)]
    if circles.shape[1] and len(static.segments):
        parts.append(np.min(_signed_distance(circles[..., :2], static.segments, static_solid)
                            - circles[..., 2], axis=1))
    if circles.shape[1] and len(static.circles):
        between = np.linalg.norm(circles[:, :, None, :2] - static.circles[:, :2], axis=-1)
        parts.append(np.min(between - circles[:, :, None, 2] - static.circles[:, 2], axis=(1, 2)))
    if segments.shape[1] and len(static.circles):
        centres = np.broadcast_to(static.circles[:, :2], (len(segments),) + static.circles[:, :2].shape)
        parts.append(np.min(_signed_distance(centres, segments, solid) - static.circles[:, 2], axis=1))
    if segments.shape[1] and len(static.segments):
        ends = np.concatenate([segments[..., :2], segments[..., 2:]], axis=1)
        static_ends = np.concatenate([static.segments[:, :2], static.segments[:, 2:]])
        static_ends = np.broadcast_to(static_ends, (len(segments),) + static_ends.shape)
        apart = np.minimum(np.min(_signed_distance(ends, static.segments, static_solid), axis=1),
                           np.min(_signed_distance(static_ends, segments, solid), axis=1))
        cross = _segments_cross(segments[:, :, None], static.segments).any(axis=(1, 2))
        parts.append(np.where(cross, np.minimum(apart, 0.0), apart))
    return np.min(parts, axis=0)


def _signed_distance(points, segments, solid):
    """m, distance of points (T, P, 2) from the nearest of segments (S, 4) or (T, S, 4),
    negative inside them when solid (a closed outline, even-odd rule)."""
    p = points[:, :, None, :]
    start, end = segments[..., None, :, :2], segments[..., None, :, 2:]
    edge = end - start
    along = np.clip(np.sum((p - start) * edge, axis=-1) / np.maximum(np.sum(edge * edge, axis=-1), 1e-18),
                    0.0, 1.0)
    distance = np.linalg.norm(p - start - along[..., None] * edge, axis=-1).min(axis=-1)
    if not solid:
        return distance
    # a ray from the point towards +x crosses a closed outline an odd number of times if inside
    straddles = (start[..., 1] > p[..., 1]) != (end[..., 1] > p[..., 1])
    height = np.where(straddles, edge[..., 1], 1.0)
    crossing_x = start[..., 0] + (p[..., 1] - start[..., 1]) / height * edge[..., 0]
    inside = np.sum(straddles & (p[..., 0] < crossing_x), axis=-1) % 2 == 1
    return np.where(inside, -distance, distance)


def _segments_cross(a, b):
    """True where segments a and b (..., 4, broadcast) cross at a point inside both."""
    def side(points, s):
        return ((s[..., 2] - s[..., 0]) * (points[..., 1] - s[..., 1])
                - (s[..., 3] - s[..., 1]) * (points[..., 0] - s[..., 0]))
    return ((side(a[..., :2], b) * side(a[..., 2:], b) < 0.0)
            & (side(b[..., :2], a) * side(b[..., 2:], a) < 0.0))


def _runs(mask, join):
    """(first, last) indices of each run of True in a boolean array, runs that start fewer than
    join samples after the previous one's end taken as one."""
    edges = np.diff(np.concatenate(([0], mask.astype(np.int8), [0])))
    firsts, lasts = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    if not len(firsts):
        return []
    starts = np.flatnonzero(np.concatenate(([True], firsts[1:] - lasts[:-1] >= join)))
    return zip(firsts[starts], lasts[np.append(starts[1:] - 1, len(lasts) - 1)])
