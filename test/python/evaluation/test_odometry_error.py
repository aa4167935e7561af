"""Odometry metrics on trajectories with known answers."""
import numpy as np
import pytest

from laser_moving_obstacles.evaluation.odometry_error import absolute_trajectory_error, relative_error
from laser_moving_obstacles.evaluation.trajectory import Trajectory, align_se2, associate


def figure_eight(count=400):
    t = np.linspace(0.0, 2.0 * np.pi, count)
    xy = np.column_stack([3.0 * np.sin(t), 1.5 * np.sin(2.0 * t)])
    heading = np.unwrap(np.arctan2(np.gradient(xy[:, 1]), np.gradient(xy[:, 0])))
    return Trajectory(np.arange(count) * 0.1, xy, heading)


def test_a_rigidly_moved_trajectory_has_zero_error_after_alignment():
    truth = figure_eight()
    moved = truth.transformed(1.1, np.array([5.0, -2.0]))
    result = absolute_trajectory_error(moved, truth)
    assert result['rmse_m'] == pytest.approx(0.0, abs=1e-9)
    assert result['heading_rmse_deg'] == pytest.approx(0.0, abs=1e-7)
    assert result['alignment']['rotation_rad'] == pytest.approx(-1.1, abs=1e-9)
    relative = relative_error(moved, truth)
    assert relative['translation_percent'] == pytest.approx(0.0, abs=1e-7)
    assert relative['rotation_deg_per_m'] == pytest.approx(0.0, abs=1e-7)


def test_a_constant_offset_perpendicular_to_a_line_cannot_be_aligned_away_but_a_scale_error_shows():
    stamps = np.arange(101) * 0.1
    truth = Trajectory(stamps, np.column_stack([0.1 * np.arange(101), np.zeros(101)]), np.zeros(101))
    # Every second pose 0.1 m to the left: after the best alignment the RMSE is exactly 0.05 m.
    zigzag = truth.xy + np.column_stack([np.zeros(101), 0.1 * (np.arange(101) % 2)])
    result = absolute_trajectory_error(Trajectory(stamps, zigzag, np.zeros(101)), truth)
    assert result['rmse_m'] == pytest.approx(0.05, abs=2e-3)
    # 10 % too long steps: relative error 10 % of distance, no rotation error.
    stretched = Trajectory(stamps, truth.xy * 1.1, np.zeros(101))
    relative = relative_error(stretched, truth, segment_length=2.0)
    assert relative['translation_percent'] == pytest.approx(10.0, abs=1e-6)
    assert relative['rotation_deg_per_m'] == pytest.approx(0.0, abs=1e-9)


def test_a_heading_drift_gives_its_rate_in_degrees_per_metre():
    stamps = np.arange(201) * 0.1
    truth = Trajectory(stamps, np.column_stack([0.05 * np.arange(201), np.zeros(201)]), np.zeros(201))
    drift = np.radians(2.0) * truth.xy[:, 0]            # 2 deg per metre travelled
    estimate = Trajectory(stamps, truth.xy, drift)
    relative = relative_error(estimate, truth, segment_length=1.0)
    assert relative['rotation_deg_per_m'] == pytest.approx(2.0, rel=1e-6)


def test_association_pairs_nearest_stamps_within_tolerance_once():
    truth = Trajectory([0.0, 1.0, 2.0], np.zeros((3, 2)), np.zeros(3))
    estimate = Trajectory([0.005, 0.99, 1.01, 5.0], np.zeros((4, 2)), np.zeros(4))
    estimate_indices, truth_indices = associate(estimate, truth, 0.02)
    assert list(estimate_indices) == [0, 1] and list(truth_indices) == [0, 1]
    with pytest.raises(ValueError, match='share a stamp'):
        absolute_trajectory_error(Trajectory([9.0, 10.0], np.zeros((2, 2)), np.zeros(2)), truth)


def test_alignment_recovers_a_known_transform():
    points = np.random.default_rng(3).normal(size=(50, 2))
    angle, shift = -2.5, np.array([0.3, 7.0])
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    found_angle, found_shift = align_se2(points, points @ rotation.T + shift)
    assert found_angle == pytest.approx(angle, abs=1e-12)
    np.testing.assert_allclose(found_shift, shift, atol=1e-12)
