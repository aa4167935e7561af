"""Scans of a known room with people walking in it, ray cast by the simulator's caster, for the
tests of the made ground truth."""
import math

import numpy as np

from laser_moving_obstacles.evaluation.laser_scans import ScanSeries
from laser_moving_obstacles.sim.raycast import Primitives, cast_rays

BEAMS, ANGLE_MIN, ANGLE_INCREMENT = 361, -math.pi / 2, math.pi / 360   # 0.5 deg over 180 deg
RANGE_MAX, PERIOD, START = 8.0, 0.1, 2000.0
LEG_RADIUS = 0.06
# A room 6 m deep and 8 m wide in front of the sensor at the origin, facing +x.
ROOM = np.array([[5.0, -4.0, 5.0, 4.0], [-1.0, 4.0, 5.0, 4.0], [-1.0, -4.0, 5.0, -4.0]])


def primitives(segments, circles):
    segments = np.asarray(segments, dtype=float).reshape(-1, 4)
    circles = np.asarray(circles, dtype=float).reshape(-1, 3)
    s, c = len(segments), len(circles)
    return Primitives(segments[:, :2], segments[:, 2:], np.zeros(s, int), np.arange(s), np.zeros(s, int),
                      circles[:, :2], circles[:, 2], np.zeros(c, int), s + np.arange(c), np.zeros(c, int))


def legs(centre, offset):
    """Two leg circles at centre +- offset/2 (m)."""
    centre, offset = np.asarray(centre, dtype=float), np.asarray(offset, dtype=float)
    return [(*(centre - 0.5 * offset), LEG_RADIUS), (*(centre + 0.5 * offset), LEG_RADIUS)]


def scan_ranges(circles, pose=(0.0, 0.0, 0.0), segments=ROOM, noise=0.01, rng=None):
    """Ranges of one scan from the sensor pose (x, y, yaw) in the room, with Gaussian noise (m)."""
    angles = pose[2] + ANGLE_MIN + ANGLE_INCREMENT * np.arange(BEAMS)
    origins = np.tile(np.asarray(pose[:2], dtype=float), (BEAMS, 1))
    ranges = cast_rays(origins[None], angles[None], primitives(segments, circles)).ranges[0]
    rng = rng or np.random.default_rng(1)
    ranges = ranges + rng.normal(0.0, noise, BEAMS)
    ranges[ranges > RANGE_MAX] = np.inf
    return ranges


def series(rows, period=PERIOD):
    """A ScanSeries of the given rows of ranges, ``period`` s apart."""
    rows = np.asarray(rows, dtype=float)
    return ScanSeries(START + period * np.arange(len(rows)), rows, ANGLE_MIN, ANGLE_INCREMENT,
                      RANGE_MAX, 'laser')


def walking_person(scans, stand_scans, start, velocity, stride=0.3, period=PERIOD):
    """Per scan, (centre, leg circles) of a person standing at ``start`` for ``stand_scans`` scans,
    then walking at ``velocity`` (m/s, x and y), legs ``stride`` apart along the way walked."""
    start, velocity = np.asarray(start, dtype=float), np.asarray(velocity, dtype=float)
    direction = velocity / np.linalg.norm(velocity)
    people = []
    for index in range(scans):
        walked = max(index - stand_scans, 0) * period
        centre = start + velocity * walked
        people.append((centre, legs(centre, stride * direction)))
    return people
