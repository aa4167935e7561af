"""Gated assignment of detections to true objects (Hungarian method)."""
import numpy as np
from scipy.optimize import linear_sum_assignment


def distance_matrix(first, second):
    return np.linalg.norm(first[:, None, :] - second[None, :, :], axis=2)


def gated_assignment(detected_xy, true_xy, gate):
    """Pairs (detection index, truth index) of the minimum-distance one-to-one assignment, keeping
    pairs closer than ``gate`` metres; distances beyond the gate cannot be chosen."""
    if len(detected_xy) == 0 or len(true_xy) == 0:
        return []
    distances = distance_matrix(np.asarray(detected_xy), np.asarray(true_xy))
    # Out-of-gate pairs cost more than any set of in-gate pairs, so they never displace one.
    blocked = gate * (1.0 + min(distances.shape)) + 1.0
    costs = np.where(distances < gate, distances, blocked)
    rows, columns = linear_sum_assignment(costs)
    return [(int(r), int(c)) for r, c in zip(rows, columns) if distances[r, c] < gate]
