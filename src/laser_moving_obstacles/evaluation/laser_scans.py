"""The LaserScans of one topic of a bag as arrays: stamps, one row of ranges per scan, and the
beam geometry, with the ranges sorted out as REP 117 says."""
from dataclasses import dataclass, field

import numpy as np

from ..datasets.bag_source import bag_messages
from ..datasets.errors import DatasetError
from .simplification import beam_points


@dataclass
class ScanSeries:
    """Scans of one scanner with the same beams. ``ranges`` is scans x beams in metres: +inf where
    the beam saw nothing, NaN where the reading is invalid (see ``clean_ranges``)."""

    stamps: np.ndarray
    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_max: float
    frame_id: str
    notes: list = field(default_factory=list)

    def __len__(self):
        return len(self.stamps)

    def subset(self, indices):
        return ScanSeries(self.stamps[indices], self.ranges[indices], self.angle_min, self.angle_increment,
                          self.range_max, self.frame_id, list(self.notes))

    def points(self, index):
        """Beam endpoints of scan ``index`` in the sensor frame (beams x 2; inf or NaN where no return)."""
        with np.errstate(invalid='ignore'):
            return beam_points(self.ranges[index], self.angle_min, self.angle_increment)


def clean_ranges(ranges, range_min, range_max):
    """REP 117: +inf and readings beyond range_max are no return (+inf); NaN, -inf (too close to
    measure) and readings below range_min are invalid (NaN)."""
    ranges = np.array(ranges, dtype=float)
    with np.errstate(invalid='ignore'):
        ranges[ranges > range_max] = np.inf
        ranges[(ranges < range_min) | np.isneginf(ranges)] = np.nan
    return ranges


def read_scans(path, topic):
    """The LaserScans of ``topic``, in stamp order. Scans with another number of beams or another
    field of view than the first are skipped (a note says how many)."""
    stamps, rows, first, skipped = [], [], None, 0
    for _, message, _ in bag_messages(path, [topic]):
        if first is None:
            first = message
        elif (len(message.ranges) != len(first.ranges) or
              abs(message.angle_min - first.angle_min) > 1e-6 or
              abs(message.angle_increment - first.angle_increment) > 1e-9):
            skipped += 1
            continue
        stamps.append(message.header.stamp.to_sec())
        rows.append(clean_ranges(message.ranges, message.range_min, message.range_max))
    if first is None:
        raise DatasetError(path, '', 'no message on %s' % topic)
    order = np.argsort(stamps, kind='stable')   # header stamps, whatever the recording order
    notes = ['skipped %d scan(s) of %s whose beams differ from the first scan (%d beams)'
             % (skipped, topic, len(first.ranges))] if skipped else []
    return ScanSeries(np.array(stamps)[order], np.array(rows)[order], first.angle_min, first.angle_increment,
                      first.range_max, first.header.frame_id, notes)
