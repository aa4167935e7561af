"""Reader for MRPT rawlogs through the compiled helper ``rawlog_dump`` (MRPT has no Python bindings
in Debian). The helper streams 2D laser scans and odometry increments as text lines; this module
turns them into a ``LaserLog``: one scan record per CObservation2DRangeScan and the wheel odometry
integrated from the pose changes of CActionRobotMovement2D, as a pose at every scan.

A rawlog that breaks off (truncated or corrupt entry) keeps the entries read before it; the broken
entry is reported in ``LaserLog.skipped``. A file without a readable scan is an error.
"""
import os
import shutil
import subprocess

import numpy as np

from .errors import DatasetError, SkippedRecord
from .records import LaserLog, LaserScanRecord, PoseRecord, compose

HELPER_NAME = 'rawlog_dump'
HELPER_ENVIRONMENT_VARIABLE = 'LMO_RAWLOG_DUMP'
STREAM_HEADER = 'RAWLOG_DUMP 1'


def find_helper():
    """Path of ``rawlog_dump``: $LMO_RAWLOG_DUMP, the catkin workspaces, then PATH."""
    explicit = os.environ.get(HELPER_ENVIRONMENT_VARIABLE)
    if explicit:
        return explicit
    try:
        from catkin.find_in_workspaces import find_in_workspaces
        found = find_in_workspaces(['libexec'], project='laser_moving_obstacles',
                                   path=HELPER_NAME, first_match_only=True)
        if found:
            return found[0]
    except ImportError:
        pass
    on_path = shutil.which(HELPER_NAME)
    if on_path:
        return on_path
    raise DatasetError(HELPER_NAME, '', 'helper not found: build the package (catkin_make %s) '
                       'or set %s' % (HELPER_NAME, HELPER_ENVIRONMENT_VARIABLE))


def _scan_from_fields(fields, location):
    # SCAN entry stamp label x y z yaw pitch roll aperture max_range n r_0..r_n-1 validity
    stamp = float(fields[2])
    x, y, z, yaw = (float(value) for value in fields[4:8])
    aperture, max_range = float(fields[10]), float(fields[11])
    count = int(fields[12])
    if len(fields) != 14 + count:
        raise ValueError('%d beams need %d fields, found %d' % (count, 14 + count, len(fields)))
    ranges = np.asarray(fields[13:13 + count], dtype=np.float32)
    validity = np.frombuffer(fields[13 + count].encode('ascii'), dtype=np.uint8) == ord('1')
    if validity.size != count:
        raise ValueError('validity has %d flags for %d beams' % (validity.size, count))
    increment = aperture / (count - 1) if count > 1 else 0.0
    return LaserScanRecord(
        stamp=stamp, ranges=np.where(validity, ranges, np.float32(np.inf)).astype(np.float32),
        angle_min=-0.5 * aperture, angle_increment=increment, range_min=0.0, range_max=max_range,
        sensor_offset=(x, y, yaw), sensor_height=z, location=location)


def parse_dump(lines, path):
    """Builds a ``LaserLog`` from the helper's output lines."""
    log = LaserLog(path=str(path), format='rawlog')
    lines = iter(lines)
    first = next(lines, '').rstrip('\n')
    if first != STREAM_HEADER:
        raise DatasetError(path, '', 'unexpected output of %s: %r' % (HELPER_NAME, first[:80]))
    pose = (0.0, 0.0, 0.0)
    pending_stamp = None
    ended = False
    for line in lines:
        fields = line.split()
        if not fields:
            continue
        kind = fields[0]
        location = 'entry %s' % (fields[1] if len(fields) > 1 else '?')
        try:
            if kind == 'SCAN':
                scan = _scan_from_fields(fields, location)
                log.scans.append(scan)
                log.odometry.append(PoseRecord(scan.stamp, *pose))
                pending_stamp = None
            elif kind == 'ODOM':
                dx, dy, dyaw = (float(value) for value in fields[3:6])
                pose = compose(pose, (dx, dy, dyaw))
                pending_stamp = float(fields[2])
            elif kind == 'OTHER':
                continue
            elif kind == 'ERROR':
                log.skipped.append(SkippedRecord(
                    location, 'unreadable, the rest of the file is lost: %s' % ' '.join(fields[2:])))
            elif kind == 'END':
                ended = True
        except (ValueError, IndexError) as error:
            log.skipped.append(SkippedRecord(location, 'bad %s record: %s' % (kind, error)))
    if pending_stamp is not None and pending_stamp == pending_stamp:
        log.odometry.append(PoseRecord(pending_stamp, *pose))
    if not ended and not any('unreadable' in record.reason for record in log.skipped):
        log.skipped.append(SkippedRecord('end', '%s stopped early' % HELPER_NAME))
    if not log.scans:
        reason = 'no readable 2D laser scan'
        if log.skipped:
            reason += ' (%s)' % log.skipped[0]
        raise DatasetError(path, log.skipped[0].location if log.skipped else '', reason)
    return log.sort()


def read_rawlog(path, helper=None):
    """Reads an MRPT rawlog (plain or gzip-compressed) through ``rawlog_dump``."""
    if not os.path.isfile(str(path)):
        raise DatasetError(path, '', 'no such file')
    helper = helper or find_helper()
    try:
        # A corrupt file's bytes may reach the output (a class name read from it): never a decode error.
        result = subprocess.run([helper, str(path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                encoding='utf-8', errors='replace', check=False)
    except OSError as error:
        raise DatasetError(path, '', 'cannot run %s: %s' % (helper, error))
    lines = result.stdout.splitlines()
    if result.returncode < 0:
        # Killed by a signal: MRPT's deserializer crashed on a corrupt entry. What it wrote before
        # is kept; the entry after the last one written is where it stopped.
        last = lines[-1].split() if len(lines) > 1 else []
        entry = int(last[1]) + 1 if len(last) > 1 and last[1].isdigit() else 0
        lines.append('ERROR %d %s crashed (signal %d) reading it' % (entry, HELPER_NAME, -result.returncode))
    elif result.returncode not in (0, 3):
        raise DatasetError(path, '', '%s failed (exit %d): %s'
                           % (HELPER_NAME, result.returncode, result.stderr.strip()))
    return parse_dump(lines, path)
