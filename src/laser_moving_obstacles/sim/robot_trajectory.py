"""The robot's ground-truth motion: a differential-drive profile of constant (v, omega) pieces,
given directly or compiled from waypoints (turn on the spot, drive straight, wait)."""
from dataclasses import dataclass
import math

import numpy as np

_EPS = 1e-12


@dataclass(frozen=True)
class ProfilePiece:
    """Constant forward speed v (m/s) and turn rate omega (rad/s) for duration seconds."""
    duration: float
    v: float
    omega: float


class RobotTrajectory:
    """Pose (x, y, yaw) of base_link in the world as a function of time, exact on arcs."""

    def __init__(self, start_pose, pieces):
        self.start_pose = np.asarray(start_pose, dtype=float)
        pieces = [p for p in pieces if p.duration > 0.0]
        durations = np.array([p.duration for p in pieces], dtype=float)
        self.piece_start = np.concatenate(([0.0], np.cumsum(durations)))
        # a last piece standing still forever
        self.v = np.array([p.v for p in pieces] + [0.0])
        self.omega = np.array([p.omega for p in pieces] + [0.0])
        self.end_time = float(self.piece_start[-1])
        start = [self.start_pose]
        distance = [0.0]
        for i, duration in enumerate(durations):
            start.append(self._advance(start[-1], self.v[i], self.omega[i], duration))
            distance.append(distance[-1] + self.v[i] * duration)
        self.piece_pose = np.array(start)
        self.piece_distance = np.array(distance)

    @staticmethod
    def _advance(pose, v, omega, dt):
        x, y, yaw = pose
        if abs(omega) > _EPS:
            return np.array([x + v / omega * (math.sin(yaw + omega * dt) - math.sin(yaw)),
                             y - v / omega * (math.cos(yaw + omega * dt) - math.cos(yaw)),
                             yaw + omega * dt])
        return np.array([x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw])

    def _piece(self, times):
        times = np.asarray(times, dtype=float)
        index = np.minimum(np.maximum(np.searchsorted(self.piece_start, times, side='right') - 1, 0),
                           len(self.v) - 1)
        return index, np.maximum(times - self.piece_start[index], 0.0)

    def poses(self, times):
        """(N, 3) poses at times (s, increasing); yaw is continuous (not wrapped)."""
        times = np.asarray(times, dtype=float)
        first, last = self._piece(times[[0, -1]])[0]
        if first == last:
            # all times in one piece: its constants as scalars
            index = first
            dt = np.maximum(times - self.piece_start[index], 0.0)
        else:
            index, dt = self._piece(times)
        x0, y0, yaw0 = self.piece_pose[index].T
        v, omega = self.v[index], self.omega[index]
        yaw = yaw0 + omega * dt
        if np.ndim(index) == 0:
            if abs(omega) > _EPS:
                x = x0 + v / omega * (np.sin(yaw) - math.sin(yaw0))
                y = y0 - v / omega * (np.cos(yaw) - math.cos(yaw0))
            else:
                x = x0 + v * math.cos(yaw0) * dt
                y = y0 + v * math.sin(yaw0) * dt
            return np.stack([x, y, yaw], axis=-1)
        turning = np.abs(omega) > _EPS
        safe = np.where(turning, omega, 1.0)
        x = np.where(turning, x0 + v / safe * (np.sin(yaw) - np.sin(yaw0)), x0 + v * dt * np.cos(yaw0))
        y = np.where(turning, y0 - v / safe * (np.cos(yaw) - np.cos(yaw0)), y0 + v * dt * np.sin(yaw0))
        return np.stack([x, y, yaw], axis=-1)

    def velocities(self, times):
        """(N, 2): forward speed (m/s) and turn rate (rad/s) at times."""
        index, _ = self._piece(times)
        return np.stack([self.v[index], self.omega[index]], axis=-1)

    def distance(self, times):
        """m travelled along the heading since the start (backward counts negative), at times."""
        index, dt = self._piece(times)
        return self.piece_distance[index] + self.v[index] * dt


def pieces_from_waypoints(start_pose, waypoints, turn_rate):
    """Profile pieces that visit waypoints: turn on the spot (turn_rate, rad/s) towards the next
    point, drive straight at its speed, then turn to its yaw if given, then wait.

    waypoints: dicts with x, y (m), speed (m/s), optional yaw (rad) and wait (s)."""
    pieces = []
    x, y, yaw = start_pose
    for point in waypoints:
        dx, dy = point['x'] - x, point['y'] - y
        length = math.hypot(dx, dy)
        if length > 1e-9:
            heading = math.atan2(dy, dx)
            pieces.append(_turn(yaw, heading, turn_rate))
            yaw = yaw + _wrap(heading - yaw)
            pieces.append(ProfilePiece(length / point['speed'], point['speed'], 0.0))
        if point.get('yaw') is not None:
            pieces.append(_turn(yaw, point['yaw'], turn_rate))
            yaw = yaw + _wrap(point['yaw'] - yaw)
        if point.get('wait', 0.0) > 0.0:
            pieces.append(ProfilePiece(point['wait'], 0.0, 0.0))
        x, y = point['x'], point['y']
    return pieces


def _wrap(angle):
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _turn(yaw, target, turn_rate):
    delta = _wrap(target - yaw)
    return ProfilePiece(abs(delta) / turn_rate, 0.0, math.copysign(turn_rate, delta))
