"""Sensor-independent records read from laser logs (CARMEN, MRPT rawlog).

Poses are planar (x, y in metres, yaw in radians). Stamps are seconds since the epoch.
"""
import math
from dataclasses import dataclass, field
from typing import List, Tuple

import numpy as np


@dataclass
class LaserScanRecord:
    """One planar scan, beams counter-clockwise from ``angle_min``; no return is +inf."""

    stamp: float
    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    frame_id: str = 'laser'
    topic: str = 'scan'
    sensor_offset: Tuple[float, float, float] = (0.0, 0.0, 0.0)  # laser pose in base_link
    sensor_height: float = 0.0
    location: str = ''


@dataclass
class PoseRecord:
    """A planar pose at a time: wheel odometry (odom -> base_link) or a reference pose (map)."""

    stamp: float
    x: float
    y: float
    yaw: float


@dataclass
class LaserLog:
    """The contents of a laser log, sorted by time."""

    path: str
    format: str
    scans: List[LaserScanRecord] = field(default_factory=list)
    odometry: List[PoseRecord] = field(default_factory=list)
    reference: List[PoseRecord] = field(default_factory=list)
    skipped: list = field(default_factory=list)

    def sort(self):
        for records in (self.scans, self.odometry, self.reference):
            records.sort(key=lambda record: record.stamp)
        return self


def compose(a, b):
    """SE(2) composition a (+) b of (x, y, yaw) tuples."""
    cos_a, sin_a = math.cos(a[2]), math.sin(a[2])
    return (a[0] + cos_a * b[0] - sin_a * b[1], a[1] + sin_a * b[0] + cos_a * b[1],
            normalize_angle(a[2] + b[2]))


def relative(a, b):
    """SE(2) pose of b seen from a: (-a) (+) b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    cos_a, sin_a = math.cos(a[2]), math.sin(a[2])
    return (cos_a * dx + sin_a * dy, -sin_a * dx + cos_a * dy, normalize_angle(b[2] - a[2]))


def normalize_angle(angle):
    """Angle wrapped into [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
