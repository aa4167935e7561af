"""Ground truth from the foreground returns of each scan, however they were found (in front of a
static robot's background, or in the free space of a map): persons clustered per scan, tracked in
a fixed frame, their motion judged, and the rows of the CSV that ``evaluate`` reads."""
from dataclasses import dataclass, field

import numpy as np

from .object_csv import track_rows
from .person_clusters import ClusterParameters, person_clusters
from .truth_tracks import Frame, TrackParameters, track_clusters


@dataclass
class GroundTruth:
    stamps: np.ndarray        # s, of every scan used
    foreground: np.ndarray    # scans x beams, True on foreground returns
    frames: list              # truth_tracks.Frame per scan (fixed frame)
    tracks: list              # truth_tracks.Track
    rows: list                # object_csv.track_rows
    notes: list = field(default_factory=list)

    def summary(self):
        """Counts for people: tracks, moving ones, scans with a moving visible object."""
        moving = [row for row in self.rows if row[4] == 1 and row[5] > 0]
        return {'scans': len(self.stamps), 'tracks': len(self.tracks),
                'moving_tracks': sum(1 for t in self.tracks if (t.moving == 1).any()),
                'object_scans': len(self.rows), 'moving_object_scans': len(moving),
                'scans_with_moving_object': len({row[0] for row in moving}),
                'hidden_object_scans': sum(1 for row in self.rows if row[5] == 0),
                'undecided_tracks': sum(1 for t in self.tracks if (t.moving < 0).all())}


def identity(_, xy):
    return np.asarray(xy, dtype=float)


def foreground_truth(series, foreground, to_fixed=identity, to_sensor=identity,
                     clusters=ClusterParameters(), tracking=TrackParameters()):
    """GroundTruth of a ``laser_scans.ScanSeries`` whose foreground returns are ``foreground``
    (scans x beams). ``to_fixed(i, xy)`` and ``to_sensor(i, xy)`` map points of scan i between its
    sensor frame and the fixed frame the tracks live in (the identity for a static robot)."""
    frames = []
    for index in range(len(series)):
        points = series.points(index)[foreground[index]]
        found = person_clusters(points, clusters)
        centres = np.array([c.centre for c in found]).reshape(-1, 2)
        frames.append(Frame(series.stamps[index], to_fixed(index, centres).reshape(-1, 2),
                            np.array([c.beams for c in found], dtype=int)))
    tracks = track_clusters(frames, tracking)
    rows = track_rows(tracks, frames, to_sensor)
    return GroundTruth(series.stamps, foreground, frames, tracks, rows, list(series.notes))
