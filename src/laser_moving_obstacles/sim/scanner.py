"""Parameters of a planar laser scanner and the beam geometry they imply."""
from dataclasses import dataclass, fields, replace
import numpy as np

from laser_moving_obstacles.limits import MAX_BEAMS, MAX_RANGE, MAX_SCAN_TIME, MIN_SCAN_TIME


@dataclass(frozen=True)
class ScannerModel:
    """A planar scanner. Angles in rad, ranges in m, times in s (see docs/simulator.md)."""
    name: str
    beams: int                      # beams per scan
    angle_min: float                # rad, first beam (counter-clockwise, x forward)
    angle_increment: float          # rad between beams
    range_min: float                # m; closer returns are reported as -inf (REP-117)
    range_max: float                # m; no return beyond it: +inf (REP-117)
    scan_time: float                # s between scans
    time_increment: float           # s between beams (beams are taken in sequence)
    sigma_near: float               # m, range sigma at and below near_range
    near_range: float               # m
    sigma_far: float                # m, range sigma at and beyond far_range
    far_range: float                # m
    range_bias: float = 0.0         # m, added to every range
    range_scale_error: float = 0.0  # relative, range multiplied by (1 + it)
    reference_reflectivity: float = 0.9  # reflectance at which range_max is specified
    dropout_probability: float = 0.0     # extra probability that any beam returns nothing
    mixed_pixel_probability: float = 0.5  # probability that a depth edge yields a mixed pixel
    mixed_pixel_min_jump: float = 0.1     # m, range jump between neighbours that counts as an edge
    incidence_cos_min: float = 0.05  # cos of the grazing angle beyond which no return comes back
    range_resolution: float = 0.001  # m, ranges are rounded to it (0 disables)

    @property
    def angle_max(self):
        """rad, the last beam's angle."""
        return self.angle_min + (self.beams - 1) * self.angle_increment

    def beam_angles(self):
        """rad, angle of every beam in the scanner frame."""
        return self.angle_min + self.angle_increment * np.arange(self.beams)

    def sigma(self, ranges):
        """m, range sigma: piecewise linear between (near_range, sigma_near) and
        (far_range, sigma_far), constant outside."""
        return np.interp(ranges, [self.near_range, self.far_range], [self.sigma_near, self.sigma_far])

    def with_overrides(self, overrides):
        """A copy with the given fields replaced (raises KeyError naming an unknown field)."""
        known = {f.name for f in fields(self)}
        for key in overrides:
            if key not in known:
                raise KeyError(key)
        return replace(self, **overrides)


SCANNER_FIELDS = tuple(f.name for f in fields(ScannerModel))


def scanner_problem(scanner):
    """What makes `scanner` unusable, or None: a field that is not a finite number, a beam count
    outside 1-MAX_BEAMS, a zero angle increment, a first beam or an increment beyond a turn, ranges
    that are not 0 <= range_min < range_max <= MAX_RANGE, a scan time outside MIN_SCAN_TIME to
    MAX_SCAN_TIME, or a sweep longer than the scan time. (A LaserScan carries them as float32.)"""
    for field in fields(scanner):
        value = getattr(scanner, field.name)
        if field.name != 'name' and not np.isfinite(value):
            return '%s: %r is not a finite number' % (field.name, value)
    if not 1 <= scanner.beams <= MAX_BEAMS:
        return 'beams: %r is not 1-%d' % (scanner.beams, MAX_BEAMS)
    if scanner.angle_increment == 0.0:
        return 'angle_increment: must not be 0'
    if abs(scanner.angle_min) > 2 * np.pi or abs(scanner.angle_increment) > 2 * np.pi:
        return 'angle_min %r and angle_increment %r: each must be within a turn (2 pi rad)' % (
            scanner.angle_min, scanner.angle_increment)
    if not 0.0 <= scanner.range_min < scanner.range_max <= MAX_RANGE:
        return 'range_min %r and range_max %r: need 0 <= range_min < range_max <= %g m' % (
            scanner.range_min, scanner.range_max, MAX_RANGE)
    if not MIN_SCAN_TIME <= scanner.scan_time <= MAX_SCAN_TIME:
        return 'scan_time: must be %g to %g s, got %r' % (MIN_SCAN_TIME, MAX_SCAN_TIME, scanner.scan_time)
    if abs(scanner.time_increment) * (scanner.beams - 1) > scanner.scan_time:
        return 'time_increment %r: the sweep of %d beams takes longer than scan_time %r' % (
            scanner.time_increment, scanner.beams, scanner.scan_time)
    return None
