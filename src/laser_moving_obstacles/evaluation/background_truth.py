"""Ground truth of a recording from a robot standing still: per beam, the background is the range
the beam sees most of the time; returns well in front of it are foreground (people, or anything
that came and went), clustered and tracked by ``foreground_truth``."""
from dataclasses import dataclass

import numpy as np

from .foreground_truth import foreground_truth
from .person_clusters import ClusterParameters
from .truth_tracks import TrackParameters


@dataclass
class BackgroundParameters:
    window: float = 0.1             # m, half-width of the range interval the background is counted in
    margin: float = 0.3             # m, foreground lies at least this far in front of the background
    neighbour_beams: int = 1        # beams either side whose background also counts (jitter at edges)
    min_static_share: float = 0.6   # readings on the background, below which the robot is not still


def most_frequent_return(ranges, window):
    """Per beam (ranges: scans x beams, m): the finite range with the most returns within +-window
    of it (the median of those returns), and the share of the beam's valid readings they make up;
    NaN and 0 for a beam without any return."""
    frequent, share = np.full(ranges.shape[1], np.nan), np.zeros(ranges.shape[1])
    for beam in range(ranges.shape[1]):
        readings = ranges[:, beam]
        returns = np.sort(readings[np.isfinite(readings)])
        if len(returns) == 0:
            continue
        counts = np.searchsorted(returns, returns + window, 'right') - np.searchsorted(returns, returns - window)
        best = int(np.argmax(counts))
        frequent[beam] = np.median(returns[np.abs(returns - returns[best]) <= window])
        share[beam] = counts[best] / np.count_nonzero(~np.isnan(readings))
    return frequent, share


def beam_background(ranges, window):
    """m per beam (ranges: scans x beams): the range seen most often, the most frequent return
    (``most_frequent_return``), or +inf where no return is more frequent than that; NaN where a
    beam has no valid reading at all."""
    frequent, share = most_frequent_return(ranges, window)
    valid = np.maximum(np.count_nonzero(~np.isnan(ranges), axis=0), 1)
    no_return_share = np.count_nonzero(np.isposinf(ranges), axis=0) / valid
    background = np.where((share > 0) & (share >= no_return_share), frequent, np.inf)
    background[np.all(np.isnan(ranges), axis=0)] = np.nan
    return background


def nearest_neighbour_background(background, neighbour_beams):
    """m per beam: the nearest background of the beam and its neighbours (NaN counts as none)."""
    padded = np.pad(np.where(np.isnan(background), np.inf, background), neighbour_beams,
                    constant_values=np.inf)
    shifted = [padded[k:k + len(background)] for k in range(2 * neighbour_beams + 1)]
    return np.min(shifted, axis=0)


def foreground_mask(ranges, background, parameters, range_max=np.inf):
    """True on returns at least ``margin`` in front of the background of their beam and of its
    neighbours (so a beam at a depth edge that sometimes hits the near side is not foreground).
    An open beam's background lies somewhere beyond ``range_max`` (m), so only returns ``margin``
    short of it are surely in front (flickers of surfaces at the range limit are not)."""
    nearest = np.minimum(nearest_neighbour_background(background, parameters.neighbour_beams), range_max)
    with np.errstate(invalid='ignore'):
        return np.isfinite(ranges) & (ranges < nearest[None, :] - parameters.margin)


def background_share(ranges, background, margin):
    """Share of the valid readings on their beam's background: within ``margin`` of it, or no
    return on an open beam. Near 1 from a robot standing still, much lower from a moving one."""
    valid = ~np.isnan(ranges) & ~np.isnan(background)[None, :]
    with np.errstate(invalid='ignore'):
        on = (np.abs(ranges - background[None, :]) <= margin) | (np.isposinf(ranges) & np.isposinf(background)[None, :])
    return float((on & valid).sum()) / max(int(valid.sum()), 1)


def static_robot_truth(series, parameters=BackgroundParameters(), clusters=ClusterParameters(),
                       tracking=TrackParameters()):
    """(GroundTruth, background per beam) of a ``laser_scans.ScanSeries`` from a still robot.
    Raises ValueError when the scans share too little of a background for the robot to be still."""
    background = beam_background(series.ranges, parameters.window)
    share = background_share(series.ranges, background, parameters.margin)
    if share < parameters.min_static_share:
        raise ValueError('only %.0f %% of the readings lie on a common background (%.0f %% needed): '
                         'the robot moves; give reference poses' % (100 * share, 100 * parameters.min_static_share))
    foreground = foreground_mask(series.ranges, background, parameters, series.range_max)
    truth = foreground_truth(series, foreground, clusters=clusters, tracking=tracking)
    truth.notes.append('%.1f %% of the readings lie on the background' % (100 * share))
    return truth, background
