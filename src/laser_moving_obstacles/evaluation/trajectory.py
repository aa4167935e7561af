"""Planar trajectories, their time association and SE(2) alignment."""
from dataclasses import dataclass

import numpy as np


@dataclass
class Trajectory:
    """Poses (x, y in m, yaw in rad) at increasing stamps (s)."""

    stamps: np.ndarray
    xy: np.ndarray      # N x 2
    yaw: np.ndarray     # N

    def __post_init__(self):
        self.stamps = np.asarray(self.stamps, dtype=float)
        self.xy = np.asarray(self.xy, dtype=float).reshape(-1, 2)
        self.yaw = np.asarray(self.yaw, dtype=float)
        order = np.argsort(self.stamps, kind='stable')
        self.stamps, self.xy, self.yaw = self.stamps[order], self.xy[order], self.yaw[order]

    def __len__(self):
        return len(self.stamps)

    def subset(self, indices):
        return Trajectory(self.stamps[indices], self.xy[indices], self.yaw[indices])

    def transformed(self, rotation, translation):
        """The trajectory moved by the rigid transform x -> R x + t (R a rotation angle)."""
        c, s = np.cos(rotation), np.sin(rotation)
        matrix = np.array([[c, -s], [s, c]])
        return Trajectory(self.stamps, self.xy @ matrix.T + translation, wrap_angle(self.yaw + rotation))

    def path_length(self):
        return float(np.sum(np.linalg.norm(np.diff(self.xy, axis=0), axis=1)))


def wrap_angle(angle):
    return (np.asarray(angle) + np.pi) % (2.0 * np.pi) - np.pi


def associate(estimate, truth, max_difference):
    """Index pairs (i, j) matching each estimate stamp to the nearest truth stamp within
    ``max_difference`` seconds, each truth pose used once."""
    if len(truth) == 0 or len(estimate) == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    positions = np.searchsorted(truth.stamps, estimate.stamps)
    left = np.clip(positions - 1, 0, len(truth) - 1)
    right = np.clip(positions, 0, len(truth) - 1)
    nearest = np.where(np.abs(truth.stamps[left] - estimate.stamps) <=
                       np.abs(truth.stamps[right] - estimate.stamps), left, right)
    close = np.abs(truth.stamps[nearest] - estimate.stamps) <= max_difference
    estimate_indices, truth_indices = np.nonzero(close)[0], nearest[close]
    _, first = np.unique(truth_indices, return_index=True)
    first.sort()
    return estimate_indices[first], truth_indices[first]


def align_se2(source_xy, target_xy):
    """Rotation angle and translation minimising sum ||R s + t - x||^2 (Umeyama, no scale)."""
    source_mean, target_mean = source_xy.mean(axis=0), target_xy.mean(axis=0)
    covariance = (target_xy - target_mean).T @ (source_xy - source_mean)
    u, _, vt = np.linalg.svd(covariance)
    sign = np.sign(np.linalg.det(u @ vt)) or 1.0
    rotation_matrix = u @ np.diag([1.0, sign]) @ vt
    rotation = float(np.arctan2(rotation_matrix[1, 0], rotation_matrix[0, 0]))
    translation = target_mean - rotation_matrix @ source_mean
    return rotation, translation
