"""Reader for CARMEN laser logs (.clf, .log).

Lines read (fields separated by white space, ``#`` starts a comment):

* ``FLASER n r_1..r_n x y theta odom_x odom_y odom_theta timestamp [host logger_timestamp]``
  front laser; ``RLASER`` the same for the rear laser (mounted facing backwards);
* ``ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r_1..r_n
  n_remissions e_1..e_k laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv
  forward_safety side_safety turn_axis timestamp host logger_timestamp``;
* ``ODOM x y theta tv rv accel timestamp [host logger_timestamp]``: wheel odometry;
* ``TRUEPOS x y theta odom_x odom_y odom_theta timestamp [host logger_timestamp]``: reference pose;
* ``PARAM name value``: ``robot_frontlaser_offset`` / ``robot_rearlaser_offset`` (m along x),
  ``laser_front_laser_fov`` / ``laser_rear_laser_fov`` (deg), ``laser_front_laser_resolution`` /
  ``laser_rear_laser_resolution`` (deg), ``robot_front_laser_max`` / ``robot_rear_laser_max`` (m).

FLASER and RLASER carry no field of view: 180 deg centred on the laser's axis unless a PARAM says
otherwise, spread over the n beams (resolution fov / (n - 1) when no resolution is given). Ranges at
or above the maximum range are no returns (+inf), ranges at or below zero are invalid (NaN). The
timestamp is the first one after the poses (the IPC time). Robot poses of laser lines are wheel
odometry too. Other keywords (SYNC, SONAR, NMEA, ...) are ignored. A malformed line of a known kind is
skipped and reported with its line number; a log without any readable scan is an error.
"""
import math

import numpy as np

from laser_moving_obstacles.limits import MAX_BEAMS, MAX_RANGE

from .errors import DatasetError, SkippedRecord
from .records import LaserLog, LaserScanRecord, PoseRecord, relative

DEFAULT_FIELD_OF_VIEW_DEG = 180.0
DEFAULT_MAX_RANGE = 80.0

_LASER_SIDES = {
    'FLASER': dict(name='front', topic='scan', frame_id='laser', yaw=0.0),
    'RLASER': dict(name='rear', topic='scan_rear', frame_id='rear_laser', yaw=math.pi),
}


# The PARAMs the laser lines read, each a number within (low, high] (deg or m); any other PARAM
# is kept as text, unread.
_NUMBER_PARAMS = {pattern % side: bounds for side in ('front', 'rear') for pattern, bounds in (
    ('laser_%s_laser_fov', (0.0, 360.0)), ('laser_%s_laser_resolution', (0.0, 360.0)),
    ('robot_%s_laser_max', (0.0, MAX_RANGE)), ('robot_%slaser_offset', (-MAX_RANGE, MAX_RANGE)))}


class _LineError(ValueError):
    pass


def _floats(fields, what):
    try:
        return [float(value) for value in fields]
    except ValueError as error:
        raise _LineError('%s: %s' % (what, error))


def _finite_floats(fields, what):
    values = _floats(fields, what)
    if not all(math.isfinite(value) for value in values):
        raise _LineError('%s: not a finite number' % what)
    return values


def _count(field, what):
    """A count of beams or remissions: a whole number, 0 to MAX_BEAMS."""
    value = _finite_floats([field], what)[0]
    if value != int(value) or not 0 <= value <= MAX_BEAMS:
        raise _LineError('%s: %r is not a whole number from 0 to %d' % (what, field, MAX_BEAMS))
    return int(value)


def _timestamp(tail, keyword):
    """The IPC timestamp from the fields after the poses: ``t`` or ``t host logger_t``; a ROS time."""
    if len(tail) not in (1, 3):
        raise _LineError('%s: expected 1 or 3 time fields after the poses, found %d'
                         % (keyword, len(tail)))
    stamp = _finite_floats(tail[:1], keyword + ' timestamp')[0]
    if not 0.0 <= stamp < 2.0 ** 32:
        raise _LineError('%s timestamp: %r is not a ROS time (0 to 2^32 s)' % (keyword, tail[0]))
    return stamp


def _ranges_array(values, max_range):
    with np.errstate(over='ignore'):  # a range beyond float32's is +inf, beyond any maximum range
        ranges = np.asarray(values, dtype=np.float32)
    ranges = np.where(ranges >= max_range, np.float32(np.inf), ranges)
    return np.where(ranges <= 0.0, np.float32(np.nan), ranges).astype(np.float32)


class CarmenReader:
    """Parses one CARMEN log into a ``LaserLog``."""

    def __init__(self, path):
        self.path = str(path)
        self.params = {}
        self.log = LaserLog(path=self.path, format='carmen')

    def _flaser(self, keyword, fields):
        side = _LASER_SIDES[keyword]
        if not fields:
            raise _LineError('%s: no beam count' % keyword)
        count = _count(fields[0], keyword + ' beam count')
        if count < 2:
            raise _LineError('%s: beam count %d, need at least 2' % (keyword, count))
        expected = 1 + count + 6
        if len(fields) < expected + 1:
            raise _LineError('%s: %d beams need at least %d fields, found %d (truncated line?)'
                             % (keyword, count, expected + 1, len(fields)))
        ranges = _floats(fields[1:1 + count], keyword + ' ranges')
        poses = _finite_floats(fields[1 + count:expected], keyword + ' poses')
        stamp = _timestamp(fields[expected:], keyword)
        prefix = 'laser_%s_laser_' % side['name']
        fov = math.radians(self.params.get(prefix + 'fov', DEFAULT_FIELD_OF_VIEW_DEG))
        resolution = self.params.get(prefix + 'resolution')
        increment = math.radians(resolution) if resolution is not None else fov / (count - 1)
        max_range = self.params.get('robot_%s_laser_max' % side['name'], DEFAULT_MAX_RANGE)
        offset = (self.params.get('robot_%slaser_offset' % side['name'], 0.0), 0.0, side['yaw'])
        self.log.scans.append(LaserScanRecord(
            stamp=stamp, ranges=_ranges_array(ranges, max_range),
            angle_min=-0.5 * increment * (count - 1), angle_increment=increment, range_min=0.0,
            range_max=max_range, frame_id=side['frame_id'], topic=side['topic'],
            sensor_offset=offset))
        self.log.odometry.append(PoseRecord(stamp, *poses[3:6]))

    def _robotlaser(self, keyword, fields):
        if len(fields) < 8:
            raise _LineError('%s: %d fields, need at least 8 before the ranges' % (keyword, len(fields)))
        header = _finite_floats(fields[:7], keyword + ' header')
        start_angle, fov, resolution, max_range = header[1:5]
        if max(abs(start_angle), abs(fov), abs(resolution)) > 2.0 * math.pi:
            raise _LineError('%s: start angle, field of view and resolution must be within a turn (2 pi rad)'
                             % keyword)
        if not 0.0 < max_range <= MAX_RANGE:
            raise _LineError('%s: maximum range %r m is not in (0, %g]' % (keyword, max_range, MAX_RANGE))
        count = _count(fields[7], keyword + ' beam count')
        if count < 2:
            raise _LineError('%s: beam count %d, need at least 2' % (keyword, count))
        remission_index = 8 + count
        if len(fields) <= remission_index:
            raise _LineError('%s: %d beams, only %d fields (truncated line?)'
                             % (keyword, count, len(fields)))
        ranges = _floats(fields[8:remission_index], keyword + ' ranges')
        remissions = _count(fields[remission_index], keyword + ' remission count')
        pose_index = remission_index + 1 + remissions
        time_index = pose_index + 11
        if len(fields) < time_index + 1:
            raise _LineError('%s: %d beams and %d remissions need at least %d fields, found %d '
                             '(truncated line?)' % (keyword, count, remissions, time_index + 1,
                                                    len(fields)))
        poses = _finite_floats(fields[pose_index:pose_index + 6], keyword + ' poses')
        stamp = _timestamp(fields[time_index:], keyword)
        increment = resolution if resolution > 0.0 else fov / (count - 1)
        laser_pose, robot_pose = tuple(poses[0:3]), tuple(poses[3:6])
        self.log.scans.append(LaserScanRecord(
            stamp=stamp, ranges=_ranges_array(ranges, max_range), angle_min=start_angle,
            angle_increment=increment, range_min=0.0, range_max=max_range,
            sensor_offset=relative(robot_pose, laser_pose)))
        self.log.odometry.append(PoseRecord(stamp, *robot_pose))

    def _odom(self, keyword, fields):
        if len(fields) < 7:
            raise _LineError('%s: %d fields, need at least 7' % (keyword, len(fields)))
        pose = _finite_floats(fields[:3], keyword + ' pose')
        _finite_floats(fields[3:6], keyword + ' velocities')
        self.log.odometry.append(PoseRecord(_timestamp(fields[6:], keyword), *pose))

    def _truepos(self, keyword, fields):
        if len(fields) < 7:
            raise _LineError('%s: %d fields, need at least 7' % (keyword, len(fields)))
        poses = _finite_floats(fields[:6], keyword + ' poses')
        self.log.reference.append(PoseRecord(_timestamp(fields[6:], keyword), *poses[:3]))

    def _parameter(self, keyword, fields):
        if len(fields) >= 2 and fields[0] in _NUMBER_PARAMS:
            value = _finite_floats(fields[1:2], 'PARAM ' + fields[0])[0]
            low, high = _NUMBER_PARAMS[fields[0]]
            if not low < value <= high:
                raise _LineError('PARAM %s: %r is not in (%g, %g]' % (fields[0], fields[1], low, high))
            self.params[fields[0]] = value
        elif len(fields) >= 2:
            self.params[fields[0]] = fields[1]

    _HANDLERS = {'FLASER': _flaser, 'RLASER': _flaser, 'ROBOTLASER1': _robotlaser,
                 'ODOM': _odom, 'TRUEPOS': _truepos, 'PARAM': _parameter}

    def read(self):
        try:
            with open(self.path, 'rb') as stream:
                raw_lines = stream.read().split(b'\n')
        except OSError as error:
            raise DatasetError(self.path, '', 'cannot read: %s' % error.strerror)
        for number, raw in enumerate(raw_lines, start=1):
            try:
                line = raw.decode('ascii')
            except UnicodeDecodeError:
                self.log.skipped.append(SkippedRecord('line %d' % number, 'not ASCII text'))
                continue
            fields = line.split('#', 1)[0].split()
            if not fields or fields[0] not in self._HANDLERS:
                continue
            try:
                self._HANDLERS[fields[0]](self, fields[0], fields[1:])
            except (_LineError, OverflowError) as error:
                self.log.skipped.append(SkippedRecord('line %d' % number, str(error)))
        if not self.log.scans:
            reason = 'no readable FLASER, RLASER or ROBOTLASER1 line'
            if self.log.skipped:
                reason += ' (first problem at %s)' % self.log.skipped[0]
            raise DatasetError(self.path, '', reason)
        _drop_repeated_stamps(self.log.odometry)
        return self.log.sort()


def _drop_repeated_stamps(poses):
    """Keeps one odometry pose per stamp (laser lines repeat the pose of an ODOM line)."""
    seen = set()
    poses[:] = [pose for pose in poses if not (pose.stamp in seen or seen.add(pose.stamp))]


def read_carmen(path):
    """Reads a CARMEN log; raises ``DatasetError`` when nothing readable is in it."""
    return CarmenReader(path).read()
