"""Tracks of the clusters of the scans of a recording, in a fixed frame, for ground truth: gated
Hungarian association of each scan's clusters with constant-velocity predictions of the tracks,
then, with the whole track known, its speed over a centred window and a moving flag with
hysteresis. Everything is in seconds and metres, so it does not depend on the scan rate."""
from dataclasses import dataclass, field, replace

import numpy as np

from .matching import gated_assignment


@dataclass
class TrackParameters:
    gate: float = 0.4             # m, association gate around the predicted position
    max_speed: float = 2.0        # m/s, the gate grows by this much per second since last seen
    # Slow scanners (e.g. 1 Hz keyframes): the next three stretch to at least two scan periods
    # (the span to one), so a track survives to the next scan and a speed takes two scans.
    timeout: float = 0.5          # s, a track unseen for longer ends (occlusion by another person)
    speed_window: float = 0.8     # s, centred window of the speed fit (about one stride)
    min_speed_span: float = 0.3   # s, observations spanning less tell no speed
    moving_speed: float = 0.3     # m/s, a still track starts moving above this
    still_speed: float = 0.15     # m/s, a moving track stops below this


@dataclass
class Frame:
    """Clusters of one scan: centres (K x 2, fixed frame, m) and beams on each."""
    stamp: float
    centres: np.ndarray
    beams: np.ndarray


@dataclass
class Track:
    id: int
    frames: list = field(default_factory=list)      # frame indices where observed
    stamps: list = field(default_factory=list)
    positions: list = field(default_factory=list)   # fixed frame, m
    beams: list = field(default_factory=list)
    speeds: np.ndarray = None                       # m/s per observation, NaN: cannot tell
    moving: np.ndarray = None                       # per observation: 1, 0, or -1 (cannot tell)

    def add(self, frame_index, frame, cluster):
        self.frames.append(frame_index)
        self.stamps.append(frame.stamp)
        self.positions.append(np.asarray(frame.centres[cluster], dtype=float))
        self.beams.append(int(frame.beams[cluster]))


def fit_velocity(stamps, positions):
    """m/s, least-squares slope of positions (N x 2) over stamps (s)."""
    offsets = np.asarray(stamps) - np.mean(stamps)
    spread = np.sum(offsets ** 2)
    if spread == 0.0:
        return np.zeros(2)
    return offsets @ (np.asarray(positions) - np.mean(positions, axis=0)) / spread


def predicted_position(track, stamp, parameters):
    """Where a track is expected at ``stamp``: constant velocity over its last speed window."""
    stamps = np.array(track.stamps)
    recent = stamps >= stamps[-1] - parameters.speed_window
    velocity = (fit_velocity(stamps[recent], np.array(track.positions)[recent])
                if np.ptp(stamps[recent]) >= parameters.min_speed_span else np.zeros(2))
    return track.positions[-1] + velocity * (stamp - stamps[-1])


def for_scan_period(parameters, frames):
    """The parameters with timeout, speed window and span at least two (one) median scan periods."""
    stamps = np.array([frame.stamp for frame in frames])
    period = float(np.median(np.diff(stamps))) if len(stamps) > 1 else 0.0
    return replace(parameters, timeout=max(parameters.timeout, 2.0 * period),
                   speed_window=max(parameters.speed_window, 2.0 * period),
                   min_speed_span=max(parameters.min_speed_span, 0.99 * period))


def track_clusters(frames, parameters=TrackParameters()):
    """Tracks (ids from 1) of the clusters of ``frames``, in time order."""
    parameters = for_scan_period(parameters, frames)
    tracks, active = [], []
    for index, frame in enumerate(frames):
        active = [t for t in active if frame.stamp - t.stamps[-1] <= parameters.timeout]
        predicted = np.array([predicted_position(t, frame.stamp, parameters) for t in active]).reshape(-1, 2)
        gates = np.array([parameters.gate + parameters.max_speed * (frame.stamp - t.stamps[-1]) for t in active])
        matched = set()
        for cluster, track in gated_assignment(frame.centres, predicted, gates):
            active[track].add(index, frame, cluster)
            matched.add(cluster)
        for cluster in range(len(frame.centres)):
            if cluster not in matched:
                tracks.append(Track(len(tracks) + 1))
                tracks[-1].add(index, frame, cluster)
                active.append(tracks[-1])
    for track in tracks:
        judge_motion(track, parameters)
    return tracks


def track_speeds(track, parameters):
    """m/s per observation: the speed fitted over the observations within half a window of it
    (one-sided at the ends of the track); NaN where they span less than min_speed_span."""
    stamps, positions = np.array(track.stamps), np.array(track.positions)
    speeds = np.full(len(stamps), np.nan)
    for i, stamp in enumerate(stamps):
        near = np.abs(stamps - stamp) <= 0.5 * parameters.speed_window
        if np.ptp(stamps[near]) >= parameters.min_speed_span:
            speeds[i] = np.linalg.norm(fit_velocity(stamps[near], positions[near]))
    return speeds


def hysteresis(speeds, parameters):
    """1/0 per speed: moving above moving_speed until below still_speed; a NaN speed keeps the
    state before it (or after it, at the start); -1 where the track tells no speed at all."""
    known = np.nonzero(~np.isnan(speeds))[0]
    if len(known) == 0:
        return np.full(len(speeds), -1, dtype=int)
    state = speeds[known[0]] > parameters.moving_speed
    flags = np.zeros(len(speeds), dtype=int)
    for i, speed in enumerate(speeds):
        if not np.isnan(speed):
            state = speed > parameters.moving_speed if not state else speed >= parameters.still_speed
        flags[i] = int(state)
    return flags


def judge_motion(track, parameters):
    track.speeds = track_speeds(track, parameters)
    track.moving = hysteresis(track.speeds, parameters)
