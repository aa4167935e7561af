"""CARMEN log reader on logs written by the test: values, offsets, field of view, broken lines."""
import math

import numpy as np
import pytest

from laser_moving_obstacles.datasets.carmen import read_carmen
from laser_moving_obstacles.datasets.errors import DatasetError

BEAMS = 181


def flaser_line(stamp, ranges, odom, laser=None, keyword='FLASER'):
    laser = laser or odom
    fields = [keyword, str(len(ranges))] + ['%.3f' % r for r in ranges]
    fields += ['%.4f' % v for v in tuple(laser) + tuple(odom)]
    fields += ['%.6f' % stamp, 'robot', '%.6f' % (stamp + 0.001)]
    return ' '.join(fields)


def robotlaser_line(stamp, ranges, laser, robot, start=-math.pi / 2, fov=math.pi, max_range=30.0):
    resolution = fov / (len(ranges) - 1)
    fields = ['ROBOTLASER1', '0', '%.6f' % start, '%.6f' % fov, '%.8f' % resolution,
              '%.1f' % max_range, '0.01', '0', str(len(ranges))] + ['%.3f' % r for r in ranges]
    fields += ['0'] + ['%.4f' % v for v in tuple(laser) + tuple(robot)]
    fields += ['0.3', '0.1', '0.5', '0.2', '0.0', '%.6f' % stamp, 'robot', '%.6f' % stamp]
    return ' '.join(fields)


def odom_line(stamp, pose):
    return 'ODOM %.4f %.4f %.4f 0.2 0.0 0.0 %.6f robot %.6f' % (tuple(pose) + (stamp, stamp))


def write_log(tmp_path, lines, name='test.log'):
    path = tmp_path / name
    path.write_text('\n'.join(lines) + '\n')
    return path


def ramp(offset=0.0):
    return 1.0 + offset + 0.01 * np.arange(BEAMS)


def test_flaser_odom_and_truepos_are_read_in_time_order(tmp_path):
    lines = ['# CARMEN Laser Message File', 'PARAM robot_frontlaser_offset 0.25',
             'PARAM robot_front_laser_max 5.0',
             odom_line(10.05, (0.1, 0.0, 0.0)),
             flaser_line(10.0, ramp(), (0.0, 0.0, 0.0)),
             flaser_line(10.1, np.r_[ramp(0.1)[:-1], 7.0], (0.2, 0.01, 0.05)),
             'TRUEPOS 0.21 0.02 0.04 0.2 0.01 0.05 10.1 robot 10.1',
             'SYNC 10.2 robot 10.2']
    log = read_carmen(write_log(tmp_path, lines))
    assert log.skipped == []
    assert [scan.stamp for scan in log.scans] == [10.0, 10.1]
    first, second = log.scans
    np.testing.assert_allclose(first.ranges, ramp(), atol=1e-6)
    assert math.isinf(second.ranges[-1]), 'a range at or above the maximum is a no-return'
    assert first.range_max == pytest.approx(5.0)
    assert first.sensor_offset == pytest.approx((0.25, 0.0, 0.0))
    assert first.angle_min == pytest.approx(-math.pi / 2)
    assert first.angle_min + first.angle_increment * (BEAMS - 1) == pytest.approx(math.pi / 2)
    assert [pose.stamp for pose in log.odometry] == [10.0, 10.05, 10.1]
    assert (log.odometry[2].x, log.odometry[2].yaw) == pytest.approx((0.2, 0.05))
    assert [(pose.x, pose.y, pose.yaw) for pose in log.reference] == [pytest.approx((0.21, 0.02, 0.04))]


def test_rear_laser_faces_backwards_and_uses_its_own_field_of_view(tmp_path):
    lines = ['PARAM laser_rear_laser_fov 100', 'PARAM robot_rearlaser_offset -0.3',
             flaser_line(5.0, ramp()[:101], (0.0, 0.0, 0.0), keyword='RLASER')]
    scan = read_carmen(write_log(tmp_path, lines)).scans[0]
    assert scan.topic == 'scan_rear' and scan.frame_id == 'rear_laser'
    assert scan.sensor_offset == pytest.approx((-0.3, 0.0, math.pi))
    assert scan.angle_increment == pytest.approx(math.radians(1.0))
    assert scan.angle_min == pytest.approx(math.radians(-50.0))


def test_robotlaser1_gives_its_angles_and_the_laser_offset_in_the_robot_frame(tmp_path):
    robot = (2.0, 1.0, math.pi / 2)
    laser = (2.0, 1.2, math.pi / 2)            # 0.2 m ahead of the robot, which faces +y
    lines = [robotlaser_line(3.0, ramp()[:91], laser, robot, start=-math.pi / 4, fov=math.pi / 2)]
    log = read_carmen(write_log(tmp_path, lines, 'robot.clf'))
    scan = log.scans[0]
    assert scan.sensor_offset == pytest.approx((0.2, 0.0, 0.0), abs=1e-4)
    assert scan.angle_min == pytest.approx(-math.pi / 4)
    assert scan.angle_increment == pytest.approx(math.pi / 2 / 90, rel=1e-6)
    assert scan.range_max == pytest.approx(30.0)
    assert (log.odometry[0].x, log.odometry[0].y, log.odometry[0].yaw) == pytest.approx(robot, abs=1e-4)


def test_broken_lines_are_skipped_with_their_line_numbers(tmp_path):
    good = flaser_line(1.0, ramp(), (0.0, 0.0, 0.0))
    lines = [good,
             flaser_line(1.1, ramp(), (0.0, 0.0, 0.0)).replace('1.050', 'abc', 1),   # line 2
             'ODOM 0.1 0.2',                                                         # line 3
             flaser_line(1.2, ramp(), (0.1, 0.0, 0.0))]
    truncated = flaser_line(1.3, ramp(), (0.2, 0.0, 0.0))
    path = tmp_path / 'broken.log'
    path.write_text('\n'.join(lines) + '\n' + truncated[:len(truncated) // 2])        # line 5
    log = read_carmen(path)
    assert [scan.stamp for scan in log.scans] == [1.0, 1.2]
    assert [record.location for record in log.skipped] == ['line 2', 'line 3', 'line 5']
    assert 'truncated' in log.skipped[2].reason
    assert 'ranges' in log.skipped[0].reason


def test_a_log_without_a_readable_scan_is_an_error_naming_the_first_bad_line(tmp_path):
    path = write_log(tmp_path, ['PARAM x 1', 'FLASER 181 1.0 2.0'])
    with pytest.raises(DatasetError, match=r'line 2'):
        read_carmen(path)
    binary = tmp_path / 'binary.log'
    binary.write_bytes(bytes(range(256)) * 4)
    with pytest.raises(DatasetError, match=r'no readable FLASER'):
        read_carmen(binary)
