"""The paper's simplification error (eqs. 17-18) and compression ratio, per object.

For two consecutive vertices k and m of an object's simplified outline, eq. 17 takes the distance
of every noise-free (ideal) beam point between them from the line through the two vertices. Eq. 18
writes that line with its slope, which fails for vertical lines; ``distance_to_line`` uses the
cross product, valid for any direction. The noise and filtered columns of Table 2 are the RMS range
differences of the measured and median-filtered beams from the ideal ones over the same beams.
"""
import warnings

import numpy as np


def finite_median_filter(ranges, window):
    """Median of each beam's window over the beams that returned something (finite ranges).

    A beam without a return stays NaN; one next to no-returns is the median of its finite
    neighbours, not pulled towards 0 m.
    """
    ranges = np.asarray(ranges, dtype=float)
    half = window // 2
    padded = np.concatenate([np.full(half, np.nan), np.where(np.isfinite(ranges), ranges, np.nan),
                             np.full(half, np.nan)])
    windows = np.lib.stride_tricks.sliding_window_view(padded, window)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', RuntimeWarning)  # all-NaN windows of no-return beams
        filtered = np.nanmedian(windows, axis=1)
    return np.where(np.isfinite(ranges), filtered, np.nan)


def distance_to_line(points, a, b):
    """m, distance of each point (N x 2) from the line through a and b (eq. 18's line)."""
    direction = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    length = np.linalg.norm(direction)
    offsets = np.asarray(points, dtype=float) - a
    if length == 0.0:
        return np.linalg.norm(offsets, axis=1)
    return np.abs(direction[0] * offsets[:, 1] - direction[1] * offsets[:, 0]) / length


def beam_points(ranges, angle_min, angle_increment):
    angles = angle_min + angle_increment * np.arange(len(ranges))
    ranges = np.asarray(ranges, dtype=float)
    return np.column_stack([ranges * np.cos(angles), ranges * np.sin(angles)])


def outline_beam_span(outline, angle_min, angle_increment, beam_count):
    """Fractional beam index of each outline vertex (sensor frame), from its bearing."""
    bearings = np.arctan2(outline[:, 1], outline[:, 0])
    return np.clip((bearings - angle_min) / angle_increment, 0.0, beam_count - 1.0)


def object_squared_errors(outline, ideal_ranges, angle_min, angle_increment):
    """Squared eq. 17 terms of one object: each ideal beam between two consecutive vertices against
    the line through them. ``outline`` is N x 2 in the sensor frame, in scan order."""
    ideal = beam_points(ideal_ranges, angle_min, angle_increment)
    vertices = outline_beam_span(outline, angle_min, angle_increment, len(ideal_ranges))
    squared = []
    for edge in range(len(outline) - 1):
        low, high = sorted((vertices[edge], vertices[edge + 1]))
        # Beams [low, high) per edge, the last edge closed, so shared vertices count once.
        first = int(np.ceil(low - 1e-9))
        stop = int(np.floor(high + 1e-9)) + 1 if edge == len(outline) - 2 else int(np.ceil(high - 1e-9))
        beams = np.arange(first, stop)
        beams = beams[np.isfinite(ideal_ranges[beams])] if len(beams) else beams
        if len(beams):
            squared.extend(distance_to_line(ideal[beams], outline[edge], outline[edge + 1]) ** 2)
    return np.asarray(squared)


def object_beams(outline, ranges, angle_min, angle_increment):
    """Indices of the beams between an outline's first and last vertex."""
    span = outline_beam_span(outline, angle_min, angle_increment, len(ranges))
    return np.arange(int(np.ceil(span.min() - 1e-9)), int(np.floor(span.max() + 1e-9)) + 1)


class SimplificationTable:
    """Accumulates Table 2 per object id over a run: RMSE noise, filtered and simplified (m), and
    the compression (beams per outline vertex)."""

    def __init__(self, median_window=3):
        if median_window % 2 != 1:
            raise ValueError('median window must be odd, got %d' % median_window)
        self.median_window = median_window
        self.sums = {}

    def _entry(self, object_id):
        return self.sums.setdefault(object_id, dict(simplified=0.0, simplified_count=0, noise=0.0,
                                                    filtered=0.0, range_count=0, beams=0, vertices=0))

    def add_scan(self, objects, measured_ranges, ideal_ranges, angle_min, angle_increment):
        """``objects``: (id, outline N x 2 in the sensor frame) of one scan."""
        measured = np.asarray(measured_ranges, dtype=float)
        ideal = np.asarray(ideal_ranges, dtype=float)
        filtered = finite_median_filter(measured, self.median_window)
        for object_id, outline in objects:
            outline = np.asarray(outline, dtype=float).reshape(-1, 2)
            if len(outline) < 2:
                continue
            entry = self._entry(int(object_id))
            squared = object_squared_errors(outline, ideal, angle_min, angle_increment)
            entry['simplified'] += float(squared.sum())
            entry['simplified_count'] += len(squared)
            beams = object_beams(outline, measured, angle_min, angle_increment)
            valid = beams[np.isfinite(measured[beams]) & np.isfinite(ideal[beams])]
            entry['noise'] += float(np.sum((measured[valid] - ideal[valid]) ** 2))
            entry['filtered'] += float(np.sum((filtered[valid] - ideal[valid]) ** 2))
            entry['range_count'] += len(valid)
            entry['beams'] += len(valid)
            entry['vertices'] += len(outline)

    def rows(self):
        """One dict per object id: RMSE in mm (as in Table 2) and the compression ratio."""
        rows = []
        for object_id, entry in sorted(self.sums.items()):
            if entry['simplified_count'] == 0 or entry['range_count'] == 0:
                continue
            rows.append({
                'id': object_id,
                'rmse_noise_mm': 1000.0 * np.sqrt(entry['noise'] / entry['range_count']),
                'rmse_filtered_mm': 1000.0 * np.sqrt(entry['filtered'] / entry['range_count']),
                'rmse_simplified_mm': 1000.0 * np.sqrt(entry['simplified'] / entry['simplified_count']),
                'beams': entry['beams'], 'vertices': entry['vertices'],
                'compression': entry['beams'] / entry['vertices'],
            })
        return rows

    def summary(self):
        total_beams = sum(entry['beams'] for entry in self.sums.values())
        total_vertices = sum(entry['vertices'] for entry in self.sums.values())
        return {'objects': self.rows(), 'median_window': self.median_window,
                'compression': total_beams / total_vertices if total_vertices else None}
