"""Piecewise-linear motion of an obstacle through waypoints, with a start time, waits, an
optional loop, and the interval in which the obstacle exists (appears and leaves)."""
from dataclasses import dataclass
import math

import numpy as np


@dataclass
class PathState:
    """Where an obstacle is and how it moves at some times (see WaypointPath.state)."""
    positions: np.ndarray
    headings: np.ndarray
    velocities: np.ndarray
    distances: np.ndarray


class WaypointPath:
    """Position, heading, velocity and walked distance of an obstacle over time.

    waypoints: dicts with x, y (m), speed (m/s, to reach this point; ignored for the first) and
    optional wait (s, after reaching it). The obstacle stands at the first waypoint until
    start (s), then moves; with loop it returns to the first point and repeats.
    """

    def __init__(self, waypoints, start=0.0, appear=0.0, leave=math.inf, loop=False):
        self.appear = appear
        self.leave = leave
        self.loop = loop
        points = list(waypoints)
        if loop and len(points) > 1:
            points.append(dict(points[0], speed=points[1]['speed'], wait=points[0].get('wait', 0.0)))
        times = [start]
        xy = [(points[0]['x'], points[0]['y'])]
        first_wait = points[0].get('wait', 0.0) if not loop else 0.0
        if first_wait > 0.0:
            times.append(times[-1] + first_wait)
            xy.append(xy[-1])
        for point in points[1:]:
            length = math.hypot(point['x'] - xy[-1][0], point['y'] - xy[-1][1])
            if length > 1e-9:
                times.append(times[-1] + length / point['speed'])
                xy.append((point['x'], point['y']))
            if point.get('wait', 0.0) > 0.0:
                times.append(times[-1] + point['wait'])
                xy.append(xy[-1])
        self.knot_time = np.array(times)
        self.knot_xy = np.array(xy, dtype=float)
        step = np.diff(self.knot_xy, axis=0)
        step_time = np.diff(self.knot_time)
        self.knot_distance = np.concatenate(([0.0], np.cumsum(np.hypot(step[:, 0], step[:, 1]))))
        moving = np.hypot(step[:, 0], step[:, 1]) > 1e-12
        # heading of each interval: its direction, or the previous one while standing
        heading = np.zeros(len(step))
        last = math.atan2(step[moving][0, 1], step[moving][0, 0]) if moving.any() else 0.0
        for i in range(len(step)):
            if moving[i]:
                last = math.atan2(step[i, 1], step[i, 0])
            heading[i] = last
        self.interval_heading = heading
        self.interval_velocity = step / np.maximum(step_time, 1e-12)[:, None] if len(step) else step
        self.initial_heading = heading[0] if len(heading) else 0.0
        self.period = self.knot_time[-1] - self.knot_time[0] if loop else 0.0

    def exists(self, times):
        """True where the obstacle is in the world (appear <= t < leave)."""
        times = np.asarray(times, dtype=float)
        return (times >= self.appear) & (times < self.leave)

    def state(self, times):
        """PathState at times (s): positions (N, 2) m, headings (N,) rad (direction of travel,
        the last one while standing), velocities (N, 2) m/s (zero before the start, while
        waiting and after the end) and distances (N,) m walked since the start."""
        times = np.asarray(times, dtype=float)
        local = times
        laps = 0.0
        if self.loop and self.period > 0.0:
            since = np.maximum(times - self.knot_time[0], 0.0)
            laps = np.floor(since / self.period)
            local = np.where(times > self.knot_time[0], self.knot_time[0] + since - laps * self.period, times)
        positions = np.stack([np.interp(local, self.knot_time, self.knot_xy[:, 0]),
                              np.interp(local, self.knot_time, self.knot_xy[:, 1])], axis=-1)
        distances = np.interp(local, self.knot_time, self.knot_distance) + laps * self.knot_distance[-1]
        intervals = len(self.interval_heading)
        if intervals == 0:
            return PathState(positions, np.zeros(len(times)), np.zeros((len(times), 2)), distances)
        interval = np.searchsorted(self.knot_time, local, side='right') - 1
        index = np.minimum(np.maximum(interval, 0), intervals - 1)
        inside = (interval >= 0) & (interval < intervals)
        velocities = self.interval_velocity[index] * inside[:, None]
        return PathState(positions, self.interval_heading[index], velocities, distances)
