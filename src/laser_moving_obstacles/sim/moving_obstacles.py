"""Moving obstacles: rigid circles and boxes that follow a WaypointPath, and walking people whose
two legs swing while they walk. Each exposes its rigid bodies' poses over time for ray casting."""
import numpy as np


class RigidObstacle:
    """A circle or box moving along a path; a box turns to face its direction of travel."""

    def __init__(self, path, segments, circles, turns_with_heading):
        self.path = path
        self.segments = np.asarray(segments, dtype=float).reshape(-1, 4)
        self.circles = np.asarray(circles, dtype=float).reshape(-1, 3)
        self.turns_with_heading = turns_with_heading
        self.body_count = 1

    def body_primitives(self):
        """[(segments, circles)] per body, in the body frame."""
        return [(self.segments, self.circles)]

    def body_poses(self, state):
        """(1, N, 3) pose of the body in a PathState of its path."""
        yaw = state.headings if self.turns_with_heading else np.zeros(len(state.headings))
        return np.concatenate([state.positions, yaw[:, None]], axis=1)[None]

    def outlines(self, state):
        """(N, K, 2) outline points (corners; none for a circle) in the world at the N times of a
        PathState."""
        yaw = state.headings if self.turns_with_heading else np.zeros(len(state.headings))
        c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
        x, y = self.segments[:, 0], self.segments[:, 1]
        return np.stack([c * x - s * y, s * x + c * y], axis=-1) + state.positions[:, None, :]


class WalkingPerson:
    """Two legs (circles) either side of the walking direction, swinging in antiphase.

    Leg k's offset from the path point, along the heading, is
    (-1)^k * swing_amplitude * sin(2 pi d / stride_length), d the distance walked, and across it
    +-leg_separation / 2: one gait cycle (two steps) per stride_length metres; standing still
    freezes the legs where they are.
    """

    def __init__(self, path, leg_radius, leg_separation, stride_length, swing_amplitude):
        self.path = path
        self.leg_radius = leg_radius
        self.leg_separation = leg_separation
        self.stride_length = stride_length
        self.swing_amplitude = swing_amplitude
        self.body_count = 2

    def body_primitives(self):
        circle = np.array([[0.0, 0.0, self.leg_radius]])
        return [(np.zeros((0, 4)), circle), (np.zeros((0, 4)), circle)]

    def leg_positions(self, state):
        """(2, N, 2) m, centres of the two legs in a PathState of the person's path."""
        xy = state.positions
        heading = state.headings
        swing = self.swing_amplitude * np.sin(2.0 * np.pi * state.distances / self.stride_length)
        forward = np.stack([np.cos(heading), np.sin(heading)], axis=-1)
        left = np.stack([-forward[:, 1], forward[:, 0]], axis=-1)
        half = 0.5 * self.leg_separation
        return np.stack([xy + swing[:, None] * forward + half * left,
                         xy - swing[:, None] * forward - half * left])

    def body_poses(self, state):
        """(2, N, 3) poses of the legs."""
        legs = self.leg_positions(state)
        return np.concatenate([legs, np.zeros(legs.shape[:2] + (1,))], axis=2)

    def outlines(self, state):
        """(N, 2, 2) leg centres at the N times of a PathState."""
        return self.leg_positions(state).transpose(1, 0, 2)
