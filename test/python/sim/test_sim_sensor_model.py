"""Statistics of the probabilistic range model against its configured parameters."""
import math

import numpy as np
import pytest

from laser_moving_obstacles.sim.materials import material_index
from laser_moving_obstacles.sim.raycast import RayHits
from laser_moving_obstacles.sim.scanner_presets import PRESETS
from laser_moving_obstacles.sim.sensor_model import (depth_edges, detection_range, ideal_ranges,
                                                     measured_ranges)

QUIET = dict(mixed_pixel_probability=0.0, dropout_probability=0.0, range_resolution=0.0)


def flat_hits(ranges, material='normal', incidence_cos=1.0):
    ranges = np.asarray(ranges, dtype=float)
    return RayHits(ranges, np.zeros(len(ranges), int), np.full(len(ranges), material_index(material)),
                   np.full(len(ranges), incidence_cos))


def scanner(**overrides):
    return PRESETS['utm30lx'].with_overrides(dict(QUIET, **overrides))


def normal_material_without_dropout(monkeypatch):
    import laser_moving_obstacles.sim.sensor_model as model
    dropout = model._DROPOUT.copy()
    dropout[:] = 0.0
    monkeypatch.setattr(model, '_DROPOUT', dropout)


@pytest.mark.parametrize('distance, sigma', [(2.0, 0.010), (10.0, 0.010), (20.0, 0.020)])
def test_noise_mean_and_sigma_match_the_datasheet_model(monkeypatch, distance, sigma):
    normal_material_without_dropout(monkeypatch)
    s = scanner(reference_reflectivity=0.5)
    rng = np.random.default_rng(1)
    samples = 100000
    measured = measured_ranges(s, flat_hits(np.full(samples, distance)), rng)
    error = measured - distance
    # 5 standard errors of the mean and of the standard deviation
    assert abs(error.mean()) < 5 * sigma / math.sqrt(samples)
    assert error.std() == pytest.approx(sigma, rel=5 / math.sqrt(2 * samples))


def test_bias_and_scale_error_shift_the_mean(monkeypatch):
    normal_material_without_dropout(monkeypatch)
    s = scanner(range_bias=0.02, range_scale_error=0.001, reference_reflectivity=0.5)
    samples = 50000
    measured = measured_ranges(s, flat_hits(np.full(samples, 5.0)), np.random.default_rng(2))
    expected = 5.0 * 1.001 + 0.02
    assert abs(measured.mean() - expected) < 5 * 0.010 / math.sqrt(samples)


def test_oblique_incidence_and_dark_material_raise_sigma(monkeypatch):
    normal_material_without_dropout(monkeypatch)
    s = scanner()
    samples = 50000
    cos = 0.25
    oblique = measured_ranges(s, flat_hits(np.full(samples, 3.0), 'normal', cos), np.random.default_rng(3))
    assert (oblique - 3.0).std() == pytest.approx(0.010 / math.sqrt(cos), rel=0.03)
    dark = measured_ranges(s, flat_hits(np.full(samples, 3.0), 'dark'), np.random.default_rng(3))
    assert (dark - 3.0).std() == pytest.approx(0.015, rel=0.03)


def test_no_return_beyond_max_range_or_the_detection_range():
    s = scanner()
    rng = np.random.default_rng(4)
    beyond = measured_ranges(s, flat_hits(np.full(1000, 31.0), 'bright'), rng)
    assert np.all(beyond == np.inf)
    assert np.all(ideal_ranges(s, flat_hits(np.full(10, 31.0))) == np.inf)
    # dark (reflectivity 0.1) returns to 30 m * sqrt(0.1 / 0.9) = 10 m at normal incidence
    limit = detection_range(s, np.array([material_index('dark')]), np.array([1.0]))[0]
    assert limit == pytest.approx(10.0, rel=1e-9)
    dark = measured_ranges(s, flat_hits(np.array([9.0, 11.0] * 500), 'dark'), rng)
    assert np.all(np.isinf(dark[1::2]))
    assert np.mean(np.isfinite(dark[0::2])) > 0.95
    # too close: -inf (REP-117)
    close = measured_ranges(s, flat_hits(np.full(100, 0.05)), rng)
    assert np.all(close == -np.inf)


def test_shiny_surface_returns_far_only_near_normal_incidence():
    s = scanner()
    rng = np.random.default_rng(5)
    oblique_cos = math.cos(math.radians(40))
    # off the specular lobe only the diffuse reflectivity 0.05 is left: 30 m * sqrt(0.05 cos / 0.9)
    limit = detection_range(s, np.array([material_index('shiny')]), np.array([oblique_cos]))[0]
    assert limit == pytest.approx(30.0 * math.sqrt(0.05 * oblique_cos / 0.9), rel=1e-9)
    facing = measured_ranges(s, flat_hits(np.full(2000, 8.0), 'shiny', 1.0), rng)
    oblique = measured_ranges(s, flat_hits(np.full(2000, 8.0), 'shiny', oblique_cos), rng)
    assert np.mean(np.isfinite(facing)) > 0.9
    assert np.all(np.isinf(oblique))


def test_dropout_probability_is_the_no_return_rate():
    s = scanner(dropout_probability=0.1)
    samples = 40000
    measured = measured_ranges(s, flat_hits(np.full(samples, 2.0), 'bright'), np.random.default_rng(6))
    expected = 1 - (1 - 0.1) * (1 - 0.0005)
    rate = np.mean(np.isinf(measured))
    assert abs(rate - expected) < 5 * math.sqrt(expected * (1 - expected) / samples)


def test_mixed_pixels_only_at_depth_edges_and_between_the_surfaces():
    s = scanner(mixed_pixel_probability=1.0)
    # foreground at 2 m on beams 40..59, background at 6 m elsewhere
    exact = np.full(100, 6.0)
    exact[40:60] = 2.0
    rng = np.random.default_rng(7)
    mixed_beams = set()
    for _ in range(300):
        measured = measured_ranges(s, flat_hits(exact), rng)
        off = np.flatnonzero(np.isfinite(measured) & (np.abs(measured - exact) > 6 * 0.010))
        mixed_beams.update(off.tolist())
        assert np.all((measured[off] > 2.0) & (measured[off] < 6.0 + 6 * 0.010))
    assert mixed_beams == {39, 40, 59, 60}
    np.testing.assert_array_equal(depth_edges(exact, s.mixed_pixel_min_jump), [39, 59])


def test_same_generator_state_gives_the_same_scan():
    s = PRESETS['utm30lx']
    hits = flat_hits(np.linspace(1.0, 25.0, 1081))
    first = measured_ranges(s, hits, np.random.default_rng(8))
    second = measured_ranges(s, hits, np.random.default_rng(8))
    other = measured_ranges(s, hits, np.random.default_rng(9))
    np.testing.assert_array_equal(first, second)
    assert np.any(first != other)
