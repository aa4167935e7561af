"""Exact ranges of the vectorised ray caster on known geometry."""
import math

import numpy as np
import pytest

from laser_moving_obstacles.sim.raycast import Primitives
from laser_moving_obstacles.sim.raycast import cast_rays as cast_batch
from laser_moving_obstacles.sim.scanner_presets import PRESETS

UTM = PRESETS['utm30lx']


def primitives(segments=(), circles=(), body=0):
    segments = np.asarray(segments, dtype=float).reshape(-1, 4)
    circles = np.asarray(circles, dtype=float).reshape(-1, 3)
    s, c = len(segments), len(circles)
    return Primitives(segments[:, :2], segments[:, 2:], np.full(s, body), np.arange(s), np.zeros(s, int),
                      circles[:, :2], circles[:, 2], np.full(c, body), s + np.arange(c), np.zeros(c, int))


def cast_rays(origins, directions, static, moving=None, body_poses=None):
    """One scan through the batch caster."""
    hits = cast_batch(origins[None], directions[None], static, moving,
                      None if body_poses is None else body_poses[None])
    return type(hits)(hits.ranges[0], hits.objects[0], hits.materials[0], hits.incidence_cos[0])


def still(origin, yaw, scanner=UTM):
    angles = scanner.beam_angles() + yaw
    return np.tile(origin, (len(angles), 1)).astype(float), angles


def brute_force(origin, angles, segments, circles):
    """Nearest hit per beam by testing every beam against every primitive in plain Python;
    origin: one (x, y) or one per beam."""
    result = np.full(len(angles), np.inf)
    origins = np.broadcast_to(np.asarray(origin, dtype=float), (len(angles), 2))
    for i, a in enumerate(angles):
        origin = origins[i]
        dx, dy = math.cos(a), math.sin(a)
        for x0, y0, x1, y1 in segments:
            ex, ey, wx, wy = x1 - x0, y1 - y0, x0 - origin[0], y0 - origin[1]
            den = dx * ey - dy * ex
            if abs(den) < 1e-12:
                continue
            t, u = (wx * ey - wy * ex) / den, (wx * dy - wy * dx) / den
            if t > 0 and 0 <= u <= 1:
                result[i] = min(result[i], t)
        for cx, cy, r in circles:
            wx, wy = origin[0] - cx, origin[1] - cy
            b = wx * dx + wy * dy
            disc = b * b - (wx * wx + wy * wy - r * r)
            if disc >= 0 and -b - math.sqrt(disc) > 0:
                result[i] = min(result[i], -b - math.sqrt(disc))
    return result


@pytest.mark.parametrize('distance', [0.5, 3.0, 12.0])
def test_wall_at_distance_d_seen_at_angle_a_gives_d_over_cos_a(distance):
    origins, angles = still((0.0, 0.0), 0.0)
    hits = cast_rays(origins, angles, primitives([[distance, -1e3, distance, 1e3]]))
    front = np.abs(angles) < math.radians(80)
    np.testing.assert_allclose(hits.ranges[front], distance / np.cos(angles[front]), rtol=1e-12)
    np.testing.assert_allclose(hits.incidence_cos[front], np.cos(angles[front]), atol=1e-12)
    assert np.all(np.isinf(hits.ranges[np.abs(angles) > math.pi / 2 + 1e-9]))


def test_circle_range_and_angular_extent():
    origins, angles = still((0.0, 0.0), 0.0)
    hits = cast_rays(origins, angles, primitives(circles=[[5.0, 0.0, 1.0]]))
    assert hits.ranges[540] == pytest.approx(4.0, abs=1e-12)
    half_width = math.asin(1.0 / 5.0)
    hit = np.isfinite(hits.ranges)
    np.testing.assert_array_equal(hit, np.abs(angles) <= half_width)
    assert hits.incidence_cos[540] == pytest.approx(1.0, abs=1e-12)


def test_matches_brute_force_in_a_cluttered_room():
    rng = np.random.default_rng(4)
    segments = [[-6, -6, 6, -6], [6, -6, 6, 6], [6, 6, -6, 6], [-6, 6, -6, -6]]
    for cx, cy in rng.uniform(-5, 5, (8, 2)):
        w = rng.uniform(0.1, 0.5)
        segments += [[cx - w, cy - w, cx + w, cy - w], [cx + w, cy - w, cx + w, cy + w],
                     [cx + w, cy + w, cx - w, cy + w], [cx - w, cy + w, cx - w, cy - w]]
    circles = np.column_stack([rng.uniform(-5, 5, (8, 2)), rng.uniform(0.05, 0.4, 8)])
    origin = (0.3, -0.2)
    origins, angles = still(origin, 0.4)
    hits = cast_rays(origins, angles, primitives(segments, circles))
    np.testing.assert_allclose(hits.ranges, brute_force(origin, angles, segments, circles), rtol=1e-12)
    assert np.all(hits.objects >= 0)


def test_fast_turning_and_driving_sensor_near_small_objects_matches_brute_force():
    rng = np.random.default_rng(6)
    segments = [[-4, -4, 4, -4], [4, -4, 4, 4], [4, 4, -4, 4], [-4, 4, -4, -4], [0.4, -0.3, 0.5, 0.2]]
    circles = np.column_stack([rng.uniform(-1, 1, (12, 2)), rng.uniform(0.02, 0.1, 12)])
    circles = circles[np.hypot(circles[:, 0], circles[:, 1]) > circles[:, 2] + 0.35]
    beams = UTM.beams
    # 0.3 m and 0.4 rad during one sweep: far beyond a real robot, to stress the padding
    origins = np.column_stack([np.linspace(-0.15, 0.15, beams), np.zeros(beams)])
    angles = UTM.beam_angles() + np.linspace(0.0, 0.4, beams)
    hits = cast_rays(origins, angles, primitives(segments, circles))
    np.testing.assert_allclose(hits.ranges, brute_force(origins, angles, segments, circles), rtol=1e-12)


def test_full_circle_scanner_wraps_around_behind():
    scanner = PRESETS['rplidar_a1']
    origins, angles = still((0.0, 0.0), 0.0, scanner)
    hits = cast_rays(origins, angles, primitives(circles=[[-3.0, 0.0, 0.5]]))
    behind = np.abs(np.angle(np.exp(1j * (angles - math.pi)))) <= math.asin(0.5 / 3.0)
    np.testing.assert_array_equal(np.isfinite(hits.ranges), behind)
    assert hits.ranges[np.argmin(np.abs(np.abs(angles) - math.pi))] == pytest.approx(2.5, abs=1e-3)


def test_moving_body_is_cast_in_its_own_frame():
    origins, angles = still((0.0, 0.0), 0.0)
    # a wall along the body's y axis, body at x = 3 turned by 0.2 rad
    pose = np.array([[[3.0, 0.0, 0.2], [3.0, 0.0, 0.2]]])        # (bodies, first/last beam, 3)
    moving = cast_rays(origins, angles, Primitives.empty(), primitives([[0, -50, 0, 50]]), pose)
    c, s = math.cos(0.2), math.sin(0.2)
    fixed = cast_rays(origins, angles, primitives([[3 + 50 * s, -50 * c, 3 - 50 * s, 50 * c]]))
    np.testing.assert_allclose(moving.ranges, fixed.ranges, rtol=1e-12)


def test_sensor_motion_during_the_sweep_uses_each_beams_origin():
    angles = UTM.beam_angles()
    # sensor moving along +x by 1 m over the sweep, wall at x = 5
    origins = np.column_stack([np.linspace(0.0, 1.0, len(angles)), np.zeros(len(angles))])
    hits = cast_rays(origins, angles, primitives([[5.0, -1e3, 5.0, 1e3]]))
    front = np.abs(angles) < math.radians(80)
    expected = (5.0 - origins[front, 0]) / np.cos(angles[front])
    np.testing.assert_allclose(hits.ranges[front], expected, rtol=1e-12)


def test_obstacle_moving_during_the_sweep_is_seen_where_it_was_at_each_beam():
    origins, angles = still((0.0, 0.0), 0.0)
    # a small circle crossing the beams from y = -1 to y = 1 at x = 4 during the sweep
    pose = np.array([[[4.0, -1.0, 0.0], [4.0, 1.0, 0.0]]])
    hits = cast_rays(origins, angles, Primitives.empty(), primitives(circles=[[0, 0, 0.05]]), pose)
    hit_beams = np.flatnonzero(np.isfinite(hits.ranges))
    assert len(hit_beams) > 0
    fraction = hit_beams / (len(angles) - 1)
    centre_y = -1.0 + 2.0 * fraction
    # each hit beam points at where the circle was at that beam's time
    miss = np.abs(np.sin(angles[hit_beams]) * 4.0 / np.cos(angles[hit_beams]) - centre_y)
    assert np.all(miss < 0.06)


def test_a_batch_of_scans_equals_the_scans_cast_one_by_one():
    rng = np.random.default_rng(5)
    segments = [[-6, -6, 6, -6], [6, -6, 6, 6], [6, 6, -6, 6], [-6, 6, -6, -6], [2, 1, 3, 2]]
    circles = [[1.0, -2.0, 0.3], [-3.0, 1.0, 0.5]]
    moving = primitives(circles=[[0.0, 0.0, 0.2]])
    moving.circle_object[:] = 7
    origins = np.stack([np.tile(rng.uniform(-2, 2, 2), (UTM.beams, 1)) for _ in range(4)])
    directions = np.stack([UTM.beam_angles() + rng.uniform(-3, 3) for _ in range(4)])
    poses = np.array([[[[x, 2.0, 0.0], [x + 0.05, 2.0, 0.0]]] for x in (-1.0, 0.0, 1.0, 2.0)])
    present = np.array([[True], [False], [True], [True]])
    batch = cast_batch(origins, directions, primitives(segments, circles), moving, poses, present)
    for k in range(4):
        single = cast_rays(origins[k], directions[k], primitives(segments, circles),
                           moving if present[k, 0] else None, poses[k])
        np.testing.assert_array_equal(batch.ranges[k], single.ranges)
        np.testing.assert_array_equal(batch.objects[k], single.objects)
    assert np.any(batch.objects[0] == 7) and not np.any(batch.objects[1] == 7)
