"""Ground-truth tracks written as the CSV that ``evaluate`` reads (``loaders.read_object_csv``):
``stamp,id,x,y,moving,beams`` in the sensor frame, one row per object and scan, and a row with
the stamp alone for a scan with no object (so that it still counts, as a scan where nothing is)."""
import os
import tempfile

import numpy as np

COLUMNS = ('stamp', 'id', 'x', 'y', 'moving', 'beams')


def track_rows(tracks, frames, to_sensor):
    """(frame index, id, x, y, moving, beams) of every track in every scan from its first to its
    last observation. ``to_sensor(frame_index, xy)`` maps a fixed-frame position to the sensor
    frame. Scans inside a track where it was not seen get its interpolated position and beams 0
    (hidden). A track too short to tell its speed (moving -1) is written still: nearly all such
    tracks are flickers at the range limit or at edges, and a MOVING report on one is false."""
    rows = []
    for track in tracks:
        positions = np.array(track.positions)
        for index in range(track.frames[0], track.frames[-1] + 1):
            seen = np.searchsorted(track.frames, index, side='right') - 1
            if track.frames[seen] == index:
                xy, moving, beams = positions[seen], int(track.moving[seen]), track.beams[seen]
            else:
                xy = np.array([np.interp(frames[index].stamp, track.stamps, positions[:, axis]) for axis in (0, 1)])
                moving, beams = int(track.moving[seen]), 0
            moving = max(moving, 0)
            x, y = to_sensor(index, xy)
            rows.append((index, track.id, float(x), float(y), moving, beams))
    return sorted(rows)


def write_object_csv(path, stamps, rows):
    """Writes ``rows`` of ``track_rows`` for the scans ``stamps`` (s) to ``path``, through a
    temporary file renamed at the end, so a failed run leaves no partial CSV."""
    path = str(path)
    directory = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(prefix='.' + os.path.basename(path) + '.', dir=directory)
    try:
        with os.fdopen(handle, 'w') as stream:
            stream.write(','.join(COLUMNS) + '\n')
            by_scan = {}
            for row in rows:
                by_scan.setdefault(row[0], []).append(row)
            for index, stamp in enumerate(stamps):
                for _, object_id, x, y, moving, beams in by_scan.get(index, []):
                    stream.write('%.9f,%d,%.4f,%.4f,%d,%d\n' % (stamp, object_id, x, y, moving, beams))
                if index not in by_scan:
                    stream.write('%.9f,,,,,\n' % stamp)
        os.chmod(temporary, 0o644)   # mkstemp makes it private
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise
