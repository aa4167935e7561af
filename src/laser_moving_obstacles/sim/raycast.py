"""Vectorised 2-D ray casting of a batch of scans against line segments and circles.

Every ray (beam) has its own origin, direction and time, so the sensor's and the obstacles'
motion during a sweep is taken into account. Each primitive is tested only against the beams
inside its angular extent seen from the sweep's middle (padded for the motion during the
sweep), which keeps the work proportional to the beams that can hit it instead of beams x
primitives. Several scans are cast in one pass so that numpy's per-call cost is shared.
Static primitives are given in the world frame; moving ones in the frame of their body.
"""
from dataclasses import dataclass

import numpy as np

TWO_PI = 2.0 * np.pi
_EPS = 1e-9
_KEY_STRIDE = 1.0e6  # m, separates beams in the sort key of hits
_SCAN_STRIDE = 8.0 * np.pi  # rad, separates scans in the beam-angle search key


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
    """Nearest hit of every beam, arrays of shape (scans, beams): range in m (+inf if none),
    object and material index (-1 if none), cosine of the incidence angle (between the beam
    and the surface normal)."""
    ranges: np.ndarray
    objects: np.ndarray
    materials: np.ndarray
    incidence_cos: np.ndarray


def _nearest(parts, shape):
    """RayHits of the nearest of the hits (beam, range, object, material, cos) per beam."""
    count = shape[0] * shape[1]
    ranges = np.full(count, np.inf)
    objects = np.full(count, -1, dtype=int)
    materials = np.full(count, -1, dtype=int)
    incidence_cos = np.ones(count)
    parts = [p for p in parts if len(p[0])]
    if parts:
        beams, distances, hit_objects, hit_materials, hit_cos = (np.concatenate(c) for c in zip(*parts))
        # beams hit once take their hit; the others, sorted by beam then range, their nearest
        shared = np.bincount(beams, minlength=count)[beams] > 1
        chosen = np.flatnonzero(~shared)
        several = np.flatnonzero(shared)
        if len(several):
            keys = beams[several] * _KEY_STRIDE + np.minimum(distances[several], _KEY_STRIDE / 2)
            order = several[np.argsort(keys)]
            sorted_beams = beams[order]
            first = np.empty(len(order), dtype=bool)
            first[0] = True
            np.not_equal(sorted_beams[1:], sorted_beams[:-1], out=first[1:])
            chosen = np.concatenate((chosen, order[first]))
        nearest_beam = beams[chosen]
        ranges[nearest_beam] = distances[chosen]
        objects[nearest_beam] = hit_objects[chosen]
        materials[nearest_beam] = hit_materials[chosen]
        incidence_cos[nearest_beam] = hit_cos[chosen]
    return RayHits(ranges.reshape(shape), objects.reshape(shape), materials.reshape(shape),
                   incidence_cos.reshape(shape))


def _candidate_pairs(center_angle, half_width, beam_key, reference_angle):
    """(primitive index, global beam index) of every beam of scan k whose angle relative to the
    scan's first beam lies in [center - half, center + half] (mod 2 pi) of a primitive in that
    scan; half >= pi means every beam, half < 0 none. center_angle, half_width: (P, K);
    beam_key: the scans' relative beam angles, scan k offset by k * _SCAN_STRIDE, increasing.
    Pairs come ordered by primitive."""
    primitives, scans = center_angle.shape
    lo = np.mod(center_angle - reference_angle, TWO_PI) - half_width
    hi = lo + 2.0 * half_width
    # the interval and its copies shifted by -2 pi and +2 pi never share a beam
    offset = (np.arange(scans) * _SCAN_STRIDE)[:, None] + np.array([-TWO_PI, 0.0, TWO_PI])
    lo_all = lo[:, :, None] + offset
    hi_all = hi[:, :, None] + offset
    full = half_width >= np.pi
    lo_all[full] = np.inf
    lo_all[full, 1] = offset[np.nonzero(full)[1], 1] - 1.0
    hi_all[full, 1] = offset[np.nonzero(full)[1], 1] + _SCAN_STRIDE / 2
    starts = np.searchsorted(beam_key, lo_all.ravel(), side='left')
    counts = np.maximum(np.searchsorted(beam_key, hi_all.ravel(), side='right') - starts, 0)
    total = int(counts.sum())
    if total == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    pair_primitive = np.repeat(np.arange(3 * scans * primitives) // (3 * scans), counts)
    pair_beam = np.arange(total) + np.repeat(starts - (np.cumsum(counts) - counts), counts)
    return pair_primitive, pair_beam


def _segment_intervals(start, end, shift, margin):
    """Angular centre and padded half width of segments (..., 2), coordinates relative to the
    sweep's middle origin; shift: m the sensor and segment may move during the sweep."""
    start_angle = np.arctan2(start[..., 1], start[..., 0])
    sweep = np.angle(np.exp(1j * (np.arctan2(end[..., 1], end[..., 0]) - start_angle)))
    edge = end - start
    length_sq = np.maximum((edge * edge).sum(axis=-1), _EPS)
    along = np.minimum(np.maximum(-(start * edge).sum(axis=-1) / length_sq, 0.0), 1.0)
    closest = np.hypot(start[..., 0] + along * edge[..., 0], start[..., 1] + along * edge[..., 1])
    # a point at distance >= closest seen from up to shift away turns by at most asin(shift / closest)
    pad = np.arcsin(np.minimum(shift / np.maximum(closest, _EPS), 1.0)) + margin
    half_width = np.where(closest > shift, 0.5 * np.abs(sweep) + pad, np.pi)
    return start_angle + 0.5 * sweep, half_width


def _circle_intervals(center, radius, shift, margin):
    """Angular centre and padded half width of circles (..., 2) (relative coordinates)."""
    distance = np.hypot(center[..., 0], center[..., 1])
    gap = distance - radius
    outside = gap > shift
    half = np.arcsin(np.minimum(radius / np.maximum(distance, _EPS), 1.0))
    # moving by shift turns the centre by asin(shift / d) and widens the half width to
    # asin(r / (d - shift)); shift / (d - r) bounds the sum to first order, margin the rest
    pad = shift / np.maximum(gap, _EPS) + margin
    return np.arctan2(center[..., 1], center[..., 0]), np.where(outside, half + pad, np.pi)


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


class _Sweep:
    """The beams of a batch of scans, flattened: global beam g = scan * beams + beam."""

    def __init__(self, origins, directions):
        self.scans, self.beams = directions.shape
        self.count = self.scans * self.beams
        self.origin_x = origins[:, :, 0].ravel()
        self.origin_y = origins[:, :, 1].ravel()
        self.directions = directions.ravel()
        self.ray_x = np.cos(self.directions)
        self.ray_y = np.sin(self.directions)
        self.reference_angle = directions[:, 0]
        phi = directions - directions[:, :1]
        self.beam_key = (phi + (np.arange(self.scans) * _SCAN_STRIDE)[:, None]).ravel()
        middle = self.beams // 2
        self.middle_fraction = middle / max(self.beams - 1, 1)
        self.middle_origin = origins[:, middle]                                   # (K, 2)
        self.sensor_shift = np.max(np.hypot(origins[:, :, 0] - self.middle_origin[:, :1],
                                            origins[:, :, 1] - self.middle_origin[:, 1:]), axis=1)
        self.margin = 2.0 * phi[:, -1] / max(self.beams - 1, 1)                   # (K,)

    def world_rays(self, index, beam):
        return (self.origin_x.take(beam), self.origin_y.take(beam), self.ray_x.take(beam),
                self.ray_y.take(beam))


def _static_groups(sweep, p):
    """(primitives, is_segment, centre (P, K), half width (P, K), ray function) of the static
    segments and circles."""
    groups = []
    origin = sweep.middle_origin[None]           # (1, K, 2)
    shift, margin = sweep.sensor_shift[None], sweep.margin[None]
    if len(p.segment_start):
        center, half = _segment_intervals(p.segment_start[:, None] - origin,
                                          p.segment_end[:, None] - origin, shift, margin)
        groups.append((p, True, center, half, sweep.world_rays))
    if len(p.circle_center):
        center, half = _circle_intervals(p.circle_center[:, None] - origin, p.circle_radius[:, None],
                                         shift, margin)
        groups.append((p, False, center, half, sweep.world_rays))
    return groups


def _moving_groups(sweep, p, body_poses, present):
    """As _static_groups for primitives of moving bodies; body_poses (K, N, 2, 3) at the first
    and last beam of each scan, present (K, N): bodies absent from a scan get no beam."""
    groups = []
    first_pose = body_poses[:, :, 0, :]
    pose_change = body_poses[:, :, 1, :] - first_pose
    middle_pose = first_pose + sweep.middle_fraction * pose_change               # (K, N, 3)
    body_shift = np.hypot(pose_change[..., 0], pose_change[..., 1])             # (K, N)
    body_turn = np.abs(pose_change[..., 2])
    fraction = np.tile(np.arange(sweep.beams) / max(sweep.beams - 1, 1), sweep.scans)

    def to_relative(points, body):
        """(P, K, 2) points of bodies at the sweeps' middles, relative to the middle origins."""
        pose = middle_pose[:, body].transpose(1, 0, 2)                           # (P, K, 3)
        c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
        x, y = points[:, 0:1], points[:, 1:2]
        return np.stack([c * x - s * y + pose[..., 0] - sweep.middle_origin[:, 0],
                         s * x + c * y + pose[..., 1] - sweep.middle_origin[:, 1]], axis=-1)

    def shifts(body, lever):
        return (sweep.sensor_shift[:, None] + body_shift[:, body] + body_turn[:, body] * lever).T

    def body_rays(body):
        def rays(index, beam):
            scan = beam // sweep.beams
            pair_body = body[index]
            pose = first_pose[scan, pair_body] + fraction.take(beam)[:, None] * pose_change[scan, pair_body]
            c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
            rx = sweep.origin_x.take(beam) - pose[:, 0]
            ry = sweep.origin_y.take(beam) - pose[:, 1]
            local = sweep.directions.take(beam) - pose[:, 2]
            return c * rx + s * ry, c * ry - s * rx, np.cos(local), np.sin(local)
        return rays

    absent = ~present.T                                                          # (N, K)
    if len(p.segment_start):
        body = p.segment_body
        lever = np.maximum(np.hypot(*p.segment_start.T), np.hypot(*p.segment_end.T))
        center, half = _segment_intervals(to_relative(p.segment_start, body),
                                          to_relative(p.segment_end, body), shifts(body, lever),
                                          sweep.margin)
        groups.append((p, True, center, np.where(absent[body], -1.0, half), body_rays(body)))
    if len(p.circle_center):
        body = p.circle_body
        center, half = _circle_intervals(to_relative(p.circle_center, body), p.circle_radius[:, None],
                                         shifts(body, np.hypot(*p.circle_center.T)), sweep.margin)
        groups.append((p, False, center, np.where(absent[body], -1.0, half), body_rays(body)))
    return groups


def cast_rays(origins, directions, static_primitives, moving_primitives=None, body_poses=None,
              present=None):
    """Nearest hit of each beam of K scans of B beams.

    origins: (K, B, 2) m, world position of the sensor at each beam's time.
    directions: (K, B) rad, world direction of each beam, increasing with the beam index and
        spanning less than 2 pi plus the sensor's rotation during the sweep.
    static_primitives: Primitives in the world frame (their body indices are ignored).
    moving_primitives: Primitives in the frames of N bodies; body_poses: (K, N, 2, 3), the pose
        (x, y, yaw) of each body at the first and at the last beam's time of each scan,
        interpolated linearly in between (exact for obstacles moving steadily during a sweep);
        present: (K, N) bool, whether the body exists in that scan (default: always).
    """
    sweep = _Sweep(np.asarray(origins, dtype=float), np.asarray(directions, dtype=float))
    groups = _static_groups(sweep, static_primitives)
    p = moving_primitives
    if p is not None and (len(p.segment_start) or len(p.circle_center)):
        if present is None:
            present = np.ones(body_poses.shape[:2], dtype=bool)
        groups += _moving_groups(sweep, p, body_poses, present)
    parts = []
    if groups:
        # one candidate search for all groups; pairs come ordered by primitive, so the pairs of
        # each group are one slice
        sizes = np.array([len(g[2]) for g in groups])
        offsets = np.concatenate(([0], np.cumsum(sizes)))
        index, beam = _candidate_pairs(np.concatenate([g[2] for g in groups]),
                                       np.concatenate([g[3] for g in groups]),
                                       sweep.beam_key, sweep.reference_angle)
        bounds = np.searchsorted(index, offsets)
        for g, (q, is_segment, _, _, rays) in enumerate(groups):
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
            parts.append((group_beam[valid], t[valid], objects.take(kept), materials.take(kept), cos[valid]))
    return _nearest(parts, (sweep.scans, sweep.beams))
