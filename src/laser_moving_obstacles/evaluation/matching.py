"""Gated assignment of detections to true objects (Hungarian method)."""
import numpy as np
from scipy.optimize import linear_sum_assignment


def distance_matrix(first, second):
    return np.linalg.norm(first[:, None, :] - second[None, :, :], axis=2)


def gated_assignment(detected_xy, true_xy, gate):
    """Pairs (detection index, truth index) of the minimum-distance one-to-one assignment, keeping
    pairs closer than ``gate`` metres (one gate, or one per true object); distances beyond the gate
    cannot be chosen."""
    if len(detected_xy) == 0 or len(true_xy) == 0:
        return []
    distances = distance_matrix(np.asarray(detected_xy), np.asarray(true_xy))
    gates = np.broadcast_to(np.asarray(gate, dtype=float), (distances.shape[1],))
    within = distances < gates[None, :]
    # Out-of-gate pairs cost more than any set of in-gate pairs, so they never displace one.
    blocked = gates.max() * (1.0 + min(distances.shape)) + 1.0
    costs = np.where(within, distances, blocked)
    rows, columns = linear_sum_assignment(costs)
    return [(int(r), int(c)) for r, c in zip(rows, columns) if within[r, c]]
