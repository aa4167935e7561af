"""Objects of one scan, detected or true, in the sensor frame."""
from dataclasses import dataclass, field

import numpy as np


@dataclass
class ScanObjects:
    """Objects seen at one scan stamp. Positions and velocities are in the sensor frame (m, m/s;
    velocities of the objects over the ground, expressed in the sensor's axes). For detections,
    ``moving`` is the MOVING state, ``score`` the displacement over the window (m), ``decided``
    false while the state is UNKNOWN, and ``states`` and ``reasons`` the message's state and
    reason (``MovingObstacle.REASON_*``) where the bag has them. For ground truth, ``visible``
    says whether beams hit it."""

    stamp: float
    ids: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    positions: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    moving: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    velocities: np.ndarray = None
    visible: np.ndarray = None
    score: np.ndarray = None
    decided: np.ndarray = None
    states: np.ndarray = None
    reasons: np.ndarray = None

    def __post_init__(self):
        self.ids = np.asarray(self.ids, dtype=np.int64)
        count = len(self.ids)
        self.positions = np.asarray(self.positions, dtype=float).reshape(count, 2)
        self.moving = np.asarray(self.moving, dtype=bool).reshape(count)
        self.velocities = (None if self.velocities is None
                           else np.asarray(self.velocities, dtype=float).reshape(count, 2))
        self.visible = (np.ones(count, dtype=bool) if self.visible is None
                        else np.asarray(self.visible, dtype=bool).reshape(count))
        self.score = (None if self.score is None else np.asarray(self.score, dtype=float).reshape(count))
        self.decided = (np.ones(count, dtype=bool) if self.decided is None
                        else np.asarray(self.decided, dtype=bool).reshape(count))
        self.states = None if self.states is None else np.asarray(self.states, dtype=int).reshape(count)
        self.reasons = None if self.reasons is None else np.asarray(self.reasons, dtype=int).reshape(count)

    def __len__(self):
        return len(self.ids)

    def select(self, mask):
        return ScanObjects(
            self.stamp, self.ids[mask], self.positions[mask], self.moving[mask],
            None if self.velocities is None else self.velocities[mask], self.visible[mask],
            None if self.score is None else self.score[mask], self.decided[mask],
            None if self.states is None else self.states[mask], None if self.reasons is None else self.reasons[mask])


def pair_scans(detections, truth, max_time_difference):
    """(detected, true) ScanObjects pairs with stamps within ``max_time_difference`` s, in time order;
    scans of the run without ground truth are left out."""
    truth_stamps = np.array([objects.stamp for objects in truth])
    pairs = []
    if len(truth_stamps) == 0:
        return pairs
    for detected in detections:
        index = int(np.argmin(np.abs(truth_stamps - detected.stamp)))
        if abs(truth_stamps[index] - detected.stamp) <= max_time_difference:
            pairs.append((detected, truth[index]))
    return pairs
