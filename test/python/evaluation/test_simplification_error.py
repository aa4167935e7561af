"""Eqs. 17-18 on outlines with known distances, including vertical lines, and Table 2 columns."""
import numpy as np
import pytest

from laser_moving_obstacles.evaluation.simplification import (
    SimplificationTable, distance_to_line, object_squared_errors)

ANGLE_MIN, INCREMENT, BEAMS = -np.pi / 2, np.pi / 180, 181


def wall_ranges(distance):
    """Ideal ranges of a wall x = distance (a vertical line in the sensor frame)."""
    angles = ANGLE_MIN + INCREMENT * np.arange(BEAMS)
    return np.where(np.abs(angles) < np.radians(60), distance / np.cos(angles), np.inf)


def test_distance_to_vertical_and_horizontal_lines():
    points = np.array([[2.5, 7.0], [1.0, -3.0]])
    np.testing.assert_allclose(distance_to_line(points, [2.0, 0.0], [2.0, 1.0]), [0.5, 1.0])
    np.testing.assert_allclose(distance_to_line(points, [0.0, 1.0], [5.0, 1.0]), [6.0, 4.0])


def test_an_outline_on_the_wall_has_zero_error_and_a_shifted_one_its_offset():
    ideal = wall_ranges(2.0)
    on_wall = np.array([[2.0, 2.0 * np.tan(np.radians(-50))], [2.0, 2.0 * np.tan(np.radians(50))]])
    squared = object_squared_errors(on_wall, ideal, ANGLE_MIN, INCREMENT)
    assert len(squared) == 101
    assert np.sqrt(squared.mean()) == pytest.approx(0.0, abs=1e-12)
    shifted = on_wall + [0.03, 0.0]
    assert np.sqrt(object_squared_errors(shifted, ideal, ANGLE_MIN, INCREMENT).mean()) == pytest.approx(0.03, abs=1e-9)


def test_table_columns_for_known_noise_and_compression():
    angles = ANGLE_MIN + INCREMENT * np.arange(BEAMS)
    ideal = np.where(np.abs(angles) < np.radians(60), 2.0, np.inf)   # an arc of radius 2 m
    measured = ideal.copy()
    spikes = np.arange(BEAMS) % 5 == 0                      # isolated 5 cm spikes on every 5th beam
    measured[spikes] += 0.05
    object_spikes = spikes[40:141].sum()                    # beams -50 .. 50 deg
    vertex_angles = np.radians([-50.0, 0.0, 50.0])
    outline = 2.0 * np.column_stack([np.cos(vertex_angles), np.sin(vertex_angles)])
    table = SimplificationTable(median_window=3)
    table.add_scan([(7, outline)], measured, ideal, ANGLE_MIN, INCREMENT)
    row, = table.rows()
    assert row['id'] == 7
    assert row['rmse_noise_mm'] == pytest.approx(50.0 * np.sqrt(object_spikes / 101), abs=1e-6)
    assert row['rmse_filtered_mm'] == pytest.approx(0.0, abs=1e-9), 'a 3-beam median removes isolated spikes'
    # Arc points at angle phi lie 2 cos(phi - 25 deg) - 2 cos(25 deg) from the chord 0 .. 50 deg.
    phi = np.radians(np.arange(0, 51))
    chord_distances = 2.0 * np.cos(phi - np.radians(25.0)) - 2.0 * np.cos(np.radians(25.0))
    expected = np.sqrt((2.0 * np.sum(chord_distances ** 2) - chord_distances[0] ** 2) / 101)
    assert row['rmse_simplified_mm'] == pytest.approx(1000.0 * expected, rel=1e-9)
    assert (row['beams'], row['vertices']) == (101, 3)
    assert row['compression'] == pytest.approx(101 / 3)


def test_median_filter_ignores_beams_without_return():
    from laser_moving_obstacles.evaluation.simplification import finite_median_filter
    ranges = np.array([np.inf, 2.0, 2.1, 2.2, np.nan, 5.0, 9.0, 5.2, np.inf])
    filtered = finite_median_filter(ranges, 3)
    assert np.isnan(filtered[0]) and np.isnan(filtered[4]) and np.isnan(filtered[8])
    # An edge beam next to a no-return is the median of its finite neighbours only.
    assert filtered[1] == pytest.approx(2.05)
    assert filtered[3] == pytest.approx(2.15)
    assert filtered[2] == pytest.approx(2.1)
    # The outlier in the middle of three is removed.
    assert filtered[6] == pytest.approx(5.2)
