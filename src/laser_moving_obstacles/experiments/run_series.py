"""What the paper's figures show of one detector run, read once from its bag: per scan the number
of objects and of MOVING objects, and each object's track in the fixed frame."""
from dataclasses import dataclass

import numpy as np

from laser_moving_obstacles.evaluation.evaluate_run import object_tracks
from laser_moving_obstacles.evaluation.loaders import MOVING_STATE, read_bag_topics, trajectory_from_messages


@dataclass
class RunSeries:
    times: np.ndarray          # s from the first scan
    object_counts: np.ndarray  # objects per scan
    moving_counts: np.ndarray  # MOVING objects per scan
    tracks: dict               # {id: (times, positions N x 2)} in the fixed frame
    laser_odometry: object     # evaluation.trajectory.Trajectory of laser_odom, or None


def read_run_series(run_bag):
    messages = read_bag_topics(run_bag, ['/moving_obstacles', '/laser_odom'])
    arrays = messages['/moving_obstacles']
    start = arrays[0].header.stamp.to_sec() if arrays else 0.0
    return RunSeries(
        times=np.array([a.header.stamp.to_sec() - start for a in arrays]),
        object_counts=np.array([len(a.obstacles) for a in arrays], dtype=int),
        moving_counts=np.array([sum(o.state == MOVING_STATE for o in a.obstacles) for a in arrays], dtype=int),
        tracks=object_tracks(arrays),
        laser_odometry=trajectory_from_messages(messages['/laser_odom']) if messages['/laser_odom'] else None)


def step_displacements(tracks):
    """Per object, the displacement (m, fixed frame) between consecutive measurements: the paper's
    Figs. 28-29. Returns {id: (times of the later scan, steps N-1 x 2)}."""
    return {object_id: (times[1:], np.diff(positions, axis=0))
            for object_id, (times, positions) in tracks.items() if len(times) > 1}


def summary_statistics(series):
    """Mean and spread of the per-scan counts."""
    return {'scans': int(len(series.times)),
            'objects_mean': float(series.object_counts.mean()) if len(series.times) else None,
            'objects_std': float(series.object_counts.std()) if len(series.times) else None,
            'moving_mean': float(series.moving_counts.mean()) if len(series.times) else None,
            'scans_with_moving': int(np.count_nonzero(series.moving_counts)),
            'tracks': len(series.tracks)}
