"""Vectorised 2-D ray casting against line segments and circles.

Every ray (beam) has its own origin, direction and time, so the sensor's and the obstacles'
motion during a sweep is exact. Each primitive is tested only against the beams inside its
angular extent seen from the sweep's middle (padded for the motion during the sweep), which
keeps the work proportional to the beams that can hit it instead of beams x primitives.
Static primitives are given in the world frame; moving ones in the frame of their body, whose
pose is known at every beam's time.
"""
from dataclasses import dataclass

import numpy as np

TWO_PI = 2.0 * np.pi
_EPS = 1e-9
_KEY_STRIDE = 1.0e6  # m


@dataclass
class Primitives:
    """Segments and circles; per primitive its body index (moving primitives only), object index
    (into the world's object list) and material index."""
    segment_start: np.ndarray     # (S, 2) m
    segment_end: np.ndarray       # (S, 2) m
    segment_body: np.ndarray      # (S,) int
    segment_object: np.ndarray    # (S,) int
    segment_material: np.ndarray  # (S,) int
    circle_center: np.ndarray     # (C, 2) m
    circle_radius: np.ndarray     # (C,) m
    circle_body: np.ndarray       # (C,) int
    circle_object: np.ndarray     # (C,) int
    circle_material: np.ndarray   # (C,) int

    @staticmethod
    def empty():
        """No primitive at all."""
        return Primitives.concatenate([])

    @staticmethod
    def concatenate(parts):
        """One Primitives holding all of `parts`."""
        def stack(name, shape, dtype=float):
            arrays = [np.asarray(getattr(p, name), dtype=dtype).reshape(shape) for p in parts]
            empty_shape = tuple(0 if n < 0 else n for n in shape)
            return np.concatenate(arrays) if arrays else np.zeros(empty_shape, dtype=dtype)
        return Primitives(
            stack('segment_start', (-1, 2)), stack('segment_end', (-1, 2)),
            stack('segment_body', (-1,), int), stack('segment_object', (-1,), int),
            stack('segment_material', (-1,), int),
            stack('circle_center', (-1, 2)), stack('circle_radius', (-1,)),
            stack('circle_body', (-1,), int), stack('circle_object', (-1,), int),
            stack('circle_material', (-1,), int))


@dataclass
class RayHits:
    """Nearest hit of every beam: range in m (+inf if none), object and material index (-1 if
    none), cosine of the incidence angle (between the beam and the surface normal)."""
    ranges: np.ndarray
    objects: np.ndarray
    materials: np.ndarray
    incidence_cos: np.ndarray


class _Hits:
    """Hits collected over primitive groups, reduced to the nearest per beam."""

    def __init__(self):
        self.parts = []

    def add(self, beams, ranges, objects, materials, incidence_cos):
        if len(beams):
            self.parts.append((beams, ranges, objects, materials, incidence_cos))

    def nearest(self, beam_count):
        ranges = np.full(beam_count, np.inf)
        objects = np.full(beam_count, -1, dtype=int)
        materials = np.full(beam_count, -1, dtype=int)
        incidence_cos = np.ones(beam_count)
        if self.parts:
            beams, distances, hit_objects, hit_materials, hit_cos = (
                np.concatenate(column) for column in zip(*self.parts))
            # beams hit once take their hit; the others, sorted by beam then range, their nearest
            shared = np.bincount(beams, minlength=beam_count)[beams] > 1
            single = np.flatnonzero(~shared)
            several = np.flatnonzero(shared)
            chosen = single
            if len(several):
                keys = beams[several] * _KEY_STRIDE + np.minimum(distances[several], _KEY_STRIDE / 2)
                order = several[np.argsort(keys)]
                sorted_beams = beams[order]
                first = np.empty(len(order), dtype=bool)
                first[0] = True
                np.not_equal(sorted_beams[1:], sorted_beams[:-1], out=first[1:])
                chosen = np.concatenate((single, order[first]))
            nearest_beam = beams[chosen]
            ranges[nearest_beam] = distances[chosen]
            objects[nearest_beam] = hit_objects[chosen]
            materials[nearest_beam] = hit_materials[chosen]
            incidence_cos[nearest_beam] = hit_cos[chosen]
        return RayHits(ranges, objects, materials, incidence_cos)


def _candidate_pairs(center_angle, half_width, beam_phi, reference_angle):
    """(primitive index, beam index) of every beam whose angle relative to the first beam lies in
    [center - half_width, center + half_width] (mod 2 pi); half_width >= pi means every beam.
    Pairs come ordered by primitive."""
    n = len(center_angle)
    lo = np.mod(center_angle - reference_angle, TWO_PI) - half_width
    hi = lo + 2.0 * half_width
    # the interval and its copies shifted by -2 pi and +2 pi never share a beam
    shifts = np.array([-TWO_PI, 0.0, TWO_PI])
    lo_all = lo[:, None] + shifts
    hi_all = hi[:, None] + shifts
    full = half_width >= np.pi
    lo_all[full] = np.inf
    lo_all[full, 1] = -np.inf
    hi_all[full, 1] = np.inf
    starts = np.searchsorted(beam_phi, lo_all.ravel(), side='left')
    counts = np.maximum(np.searchsorted(beam_phi, hi_all.ravel(), side='right') - starts, 0)
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    pair_primitive = np.repeat(np.arange(3 * n) // 3, counts)
    pair_beam = np.arange(total) + np.repeat(starts - (np.cumsum(counts) - counts), counts)
    return pair_primitive, pair_beam


def _segment_intervals(start, end, shift, margin):
    """Angular centre and padded half width of segments (relative coordinates, sensor at 0)."""
    start_angle = np.arctan2(start[:, 1], start[:, 0])
    sweep = np.angle(np.exp(1j * (np.arctan2(end[:, 1], end[:, 0]) - start_angle)))
    edge = end - start
    length_sq = np.maximum(np.einsum('ij,ij->i', edge, edge), _EPS)
    along = np.minimum(np.maximum(-np.einsum('ij,ij->i', start, edge) / length_sq, 0.0), 1.0)
    closest = np.hypot(start[:, 0] + along * edge[:, 0], start[:, 1] + along * edge[:, 1])
    pad = shift / np.maximum(closest, _EPS) + margin
    half_width = np.where(closest > shift, 0.5 * np.abs(sweep) + pad, np.pi)
    return start_angle + 0.5 * sweep, half_width


def _circle_intervals(center, radius, shift, margin):
    """Angular centre and padded half width of circles (relative coordinates, sensor at 0)."""
    distance = np.hypot(center[:, 0], center[:, 1])
    gap = distance - radius
    outside = gap > shift
    half = np.arcsin(np.minimum(radius / np.maximum(distance, _EPS), 1.0))
    pad = shift / np.maximum(gap, _EPS) + margin
    return np.arctan2(center[:, 1], center[:, 0]), np.where(outside, half + pad, np.pi)


def _intersect_segments(ox, oy, dx, dy, start, end):
    """Ray parameter t of each ray-segment pair and the incidence cosine; valid mask."""
    ex = end[:, 0] - start[:, 0]
    ey = end[:, 1] - start[:, 1]
    wx = start[:, 0] - ox
    wy = start[:, 1] - oy
    denom = dx * ey - dy * ex
    ok = np.abs(denom) > _EPS
    safe = np.where(ok, denom, 1.0)
    t = (wx * ey - wy * ex) / safe
    u = (wx * dy - wy * dx) / safe
    valid = ok & (t > _EPS) & (u >= 0.0) & (u <= 1.0)
    incidence_cos = np.abs(denom) / np.hypot(ex, ey)
    return t, incidence_cos, valid


def _intersect_circles(ox, oy, dx, dy, center, radius):
    """Ray parameter t of the first crossing of each ray-circle pair and the incidence cosine."""
    wx = ox - center[:, 0]
    wy = oy - center[:, 1]
    b = wx * dx + wy * dy
    disc = b * b - (wx * wx + wy * wy - radius * radius)
    t = -b - np.sqrt(np.maximum(disc, 0.0))
    valid = (disc >= 0.0) & (t > _EPS)
    incidence_cos = np.abs((wx + t * dx) * dx + (wy + t * dy) * dy) / radius
    return t, incidence_cos, valid


class StaticHitCache:
    """Remembers the static primitives' hits of the last scan, reused while the sensor's beams
    are exactly the same (a standing robot on a rigid mount)."""

    def __init__(self):
        self.origins = None
        self.directions = None
        self.parts = None


def cast_rays(origins, directions, static_primitives, moving_primitives=None, body_poses=None,
              static_cache=None):
    """Nearest hit of each beam.

    origins: (B, 2) m, world position of the sensor at each beam's time.
    directions: (B,) rad, world direction of each beam, increasing with the beam index and
        spanning less than 2 pi plus the sensor's rotation during the sweep.
    static_primitives: Primitives in the world frame (their body indices are ignored).
    moving_primitives: Primitives in their bodies' frames; body_poses: (N, 2, 3), the pose
        (x, y, yaw) of each body at the first and at the last beam's time, interpolated
        linearly in between (exact for obstacles moving steadily during the sweep).
    static_cache: optional StaticHitCache.
    """
    beam_count = len(directions)
    middle = beam_count // 2
    reference_angle = directions[0]
    beam_phi = directions - reference_angle
    middle_origin = origins[middle]
    sensor_shift = float(np.max(np.hypot(origins[:, 0] - middle_origin[0],
                                         origins[:, 1] - middle_origin[1])))
    margin = 2.0 * (beam_phi[-1] - beam_phi[0]) / max(beam_count - 1, 1)
    origin_x, origin_y = origins[:, 0].copy(), origins[:, 1].copy()
    hits = _Hits()

    reuse = (static_cache is not None and static_cache.parts is not None
             and np.array_equal(static_cache.origins, origins)
             and np.array_equal(static_cache.directions, directions))
    # groups of primitives: (primitives, is_segment, ray function) with their angular intervals
    groups = []
    centers = []
    halves = []
    p = static_primitives
    if reuse:
        hits.parts = list(static_cache.parts)
    else:
        ray_x, ray_y = np.cos(directions), np.sin(directions)

        def world_rays(index, beam):
            return origin_x.take(beam), origin_y.take(beam), ray_x.take(beam), ray_y.take(beam)

        if len(p.segment_start):
            center, half = _segment_intervals(p.segment_start - middle_origin,
                                              p.segment_end - middle_origin, sensor_shift, margin)
            groups.append((p, True, world_rays))
            centers.append(center)
            halves.append(half)
        if len(p.circle_center):
            center, half = _circle_intervals(p.circle_center - middle_origin, p.circle_radius,
                                             sensor_shift, margin)
            groups.append((p, False, world_rays))
            centers.append(center)
            halves.append(half)
    static_groups = len(groups)

    p = moving_primitives
    if p is not None and (len(p.segment_start) or len(p.circle_center)):
        fraction = np.arange(beam_count) / max(beam_count - 1, 1)
        first_pose, pose_change = body_poses[:, 0, :], body_poses[:, 1, :] - body_poses[:, 0, :]
        middle_pose = first_pose + fraction[middle] * pose_change
        body_shift = np.hypot(pose_change[:, 0], pose_change[:, 1])
        body_turn = np.abs(pose_change[:, 2])
        body_cos, body_sin = np.cos(middle_pose[:, 2]), np.sin(middle_pose[:, 2])

        def to_relative(points, body):
            x, y = points[:, 0], points[:, 1]
            c, s = body_cos[body], body_sin[body]
            return np.stack([c * x - s * y + middle_pose[body, 0] - middle_origin[0],
                             s * x + c * y + middle_pose[body, 1] - middle_origin[1]], axis=1)

        def body_rays(body):
            def rays(index, beam):
                pair_body = body[index]
                pose = first_pose[pair_body] + fraction[beam, None] * pose_change[pair_body]
                c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
                rx = origin_x.take(beam) - pose[:, 0]
                ry = origin_y.take(beam) - pose[:, 1]
                local = directions.take(beam) - pose[:, 2]
                return c * rx + s * ry, c * ry - s * rx, np.cos(local), np.sin(local)
            return rays

        if len(p.segment_start):
            body = p.segment_body
            lever = np.maximum(np.hypot(*p.segment_start.T), np.hypot(*p.segment_end.T))
            shift = sensor_shift + body_shift[body] + body_turn[body] * lever
            center, half = _segment_intervals(to_relative(p.segment_start, body),
                                              to_relative(p.segment_end, body), shift, margin)
            groups.append((p, True, body_rays(body)))
            centers.append(center)
            halves.append(half)
        if len(p.circle_center):
            body = p.circle_body
            shift = sensor_shift + body_shift[body] + body_turn[body] * np.hypot(*p.circle_center.T)
            center, half = _circle_intervals(to_relative(p.circle_center, body), p.circle_radius,
                                             shift, margin)
            groups.append((p, False, body_rays(body)))
            centers.append(center)
            halves.append(half)

    if groups:
        # one candidate search for all groups; pairs come ordered by primitive, so each group's
        # pairs are one slice
        sizes = np.array([len(c) for c in centers])
        offsets = np.concatenate(([0], np.cumsum(sizes)))
        index, beam = _candidate_pairs(np.concatenate(centers), np.concatenate(halves),
                                       beam_phi, reference_angle)
        bounds = np.searchsorted(index, offsets)
        for g, (q, is_segment, rays) in enumerate(groups):
            if g == static_groups and static_cache is not None and not reuse:
                static_cache.origins, static_cache.directions = origins.copy(), directions.copy()
                static_cache.parts = list(hits.parts)
            group_index = index[bounds[g]:bounds[g + 1]] - offsets[g]
            group_beam = beam[bounds[g]:bounds[g + 1]]
            if not len(group_beam):
                continue
            ox, oy, dx, dy = rays(group_index, group_beam)
            if is_segment:
                t, cos, valid = _intersect_segments(ox, oy, dx, dy, q.segment_start[group_index],
                                                    q.segment_end[group_index])
                objects, materials = q.segment_object, q.segment_material
            else:
                t, cos, valid = _intersect_circles(ox, oy, dx, dy, q.circle_center[group_index],
                                                   q.circle_radius.take(group_index))
                objects, materials = q.circle_object, q.circle_material
            kept = group_index[valid]
            hits.add(group_beam[valid], t[valid], objects.take(kept), materials.take(kept), cos[valid])
        if static_groups == len(groups) and static_cache is not None and not reuse:
            static_cache.origins, static_cache.directions = origins.copy(), directions.copy()
            static_cache.parts = list(hits.parts)
    return hits.nearest(beam_count)
