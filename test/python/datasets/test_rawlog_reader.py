"""MRPT rawlog reader (through rawlog_dump) on the real recording, against the bag converted from
it, and on truncated and corrupt copies."""
import math
import os
import pathlib

import numpy as np
import pytest

from laser_moving_obstacles.datasets.errors import DatasetError
from laser_moving_obstacles.datasets.rawlog import find_helper, read_rawlog

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
RAWLOG = DATA / 'uwb_ro-localization_demo.rawlog'
BAG = DATA / 'sick_figure8_malaga_with_reference.bag'

needs_data = pytest.mark.skipif(not (RAWLOG.exists() and BAG.exists()),
                                reason='real recordings not found in %s' % DATA)


def yaw_of(orientation):
    return 2.0 * math.atan2(orientation.z, orientation.w)


def angle_difference(a, b):
    return (a - b + math.pi) % (2.0 * math.pi) - math.pi


@pytest.fixture(scope='module')
def helper():
    return find_helper()


@pytest.fixture(scope='module')
def rawlog_and_bag(helper):
    import rosbag
    log = read_rawlog(RAWLOG, helper)
    with rosbag.Bag(str(BAG)) as bag:
        scans = [message for _, message, _ in bag.read_messages('/scan')]
        odometry = [message for _, message, _ in bag.read_messages('/odom')]
        mounting = next(bag.read_messages('/tf_static'))[1].transforms[0].transform.translation
    return log, scans, odometry, mounting


@needs_data
def test_rawlog_scans_have_the_ranges_and_geometry_of_the_converted_bag(rawlog_and_bag):
    log, scans, _, mounting = rawlog_and_bag
    assert log.skipped == []
    assert len(log.scans) == len(scans) == 343
    for record, message in zip(log.scans, scans):
        assert record.stamp == pytest.approx(message.header.stamp.to_sec(), abs=1e-6)
        expected = np.asarray(message.ranges, dtype=np.float32)
        assert np.array_equal(np.isinf(record.ranges), np.isinf(expected))
        finite = np.isfinite(expected)
        np.testing.assert_allclose(record.ranges[finite], expected[finite], atol=1e-6)
    first = log.scans[0]
    assert first.angle_min == pytest.approx(scans[0].angle_min, abs=1e-6)
    assert first.angle_increment == pytest.approx(scans[0].angle_increment, abs=1e-7)
    assert first.range_max == pytest.approx(scans[0].range_max)
    assert first.sensor_offset[0] == pytest.approx(mounting.x, abs=1e-6)
    assert first.sensor_height == pytest.approx(mounting.z, abs=1e-6)


@needs_data
def test_rawlog_odometry_integrates_to_the_odometry_of_the_converted_bag(rawlog_and_bag):
    log, _, odometry, _ = rawlog_and_bag
    assert len(log.odometry) == len(odometry)
    for pose, message in zip(log.odometry, odometry):
        assert pose.stamp == pytest.approx(message.header.stamp.to_sec(), abs=1e-6)
        position = message.pose.pose.position
        assert (pose.x, pose.y) == pytest.approx((position.x, position.y), abs=1e-5)
        assert angle_difference(pose.yaw, yaw_of(message.pose.pose.orientation)) == pytest.approx(0.0, abs=1e-5)
    assert math.hypot(log.odometry[-1].x, log.odometry[-1].y) > 1.0, 'the robot travels'


@needs_data
def test_a_truncated_rawlog_keeps_the_entries_before_the_cut_and_names_the_broken_one(tmp_path, helper):
    data = RAWLOG.read_bytes()
    truncated = tmp_path / 'truncated.rawlog'
    truncated.write_bytes(data[:len(data) // 2])
    log = read_rawlog(truncated, helper)
    assert 100 < len(log.scans) < 343
    assert len(log.skipped) == 1
    entry = int(log.skipped[0].location.split()[1])
    assert entry == 2 * len(log.scans), 'entries alternate odometry and scan: the next one broke'
    assert 'unreadable' in log.skipped[0].reason


def test_a_file_that_is_no_rawlog_is_an_error_at_entry_0(tmp_path, helper):
    junk = tmp_path / 'junk.rawlog'
    junk.write_bytes(bytes(range(256)) * 20)
    with pytest.raises(DatasetError, match=r'entry 0'):
        read_rawlog(junk, helper)
    with pytest.raises(DatasetError, match=r'no such file'):
        read_rawlog(tmp_path / 'missing.rawlog', helper)
