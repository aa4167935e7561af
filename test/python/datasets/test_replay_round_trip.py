"""Dataset -> bag -> read back, for a CARMEN log written here, the real rawlog and a bag with topic
selection and remapping; start offset and duration windows."""
import math
import os
import pathlib

import numpy as np
import pytest
import rosbag

from laser_moving_obstacles.datasets.bag_output import write_bag
from laser_moving_obstacles.datasets.errors import DatasetError
from laser_moving_obstacles.datasets.source import open_dataset

REPO = pathlib.Path(__file__).resolve().parents[3]
DATA = pathlib.Path(os.environ.get('LMO_SHARED', REPO.parent / 'shared')) / 'data' / 'real'
RAWLOG = DATA / 'uwb_ro-localization_demo.rawlog'
FIGURE8_BAG = DATA / 'sick_figure8_malaga_with_reference.bag'


def carmen_log(tmp_path, scans=20, period=0.1):
    lines = ['PARAM robot_frontlaser_offset 0.2']
    for index in range(scans):
        stamp = 100.0 + period * index
        odom = (0.05 * index, 0.0, 0.01 * index)
        ranges = 2.0 + 0.001 * index + 0.01 * np.arange(181)
        lines.append('FLASER 181 ' + ' '.join('%.3f' % r for r in ranges) +
                     ' %.4f %.4f %.4f %.4f %.4f %.4f %.6f host %.6f' % (odom + odom + (stamp, stamp)))
        lines.append('TRUEPOS %.4f 0.0 %.4f %.4f 0.0 %.4f %.6f host %.6f'
                     % (odom[0] + 0.01, odom[2], odom[0], odom[2], stamp, stamp))
    path = tmp_path / 'round_trip.log'
    path.write_text('\n'.join(lines) + '\n')
    return path


def read_back(path):
    messages = {}
    with rosbag.Bag(str(path)) as bag:
        for topic, message, stamp in bag.read_messages():
            messages.setdefault(topic, []).append((message, stamp.to_sec()))
    return messages


def test_carmen_log_to_bag_keeps_ranges_odometry_reference_and_mounting(tmp_path):
    out = tmp_path / 'out.bag'
    counts = write_bag(open_dataset(carmen_log(tmp_path)), out)
    assert counts == {'/scan': 20, '/odom': 20, '/tf': 20, '/tf_static': 1, '/reference_pose': 20}
    messages = read_back(out)
    scan, stamp = messages['/scan'][7]
    assert stamp == pytest.approx(100.7, abs=1e-6)
    assert scan.header.frame_id == 'laser'
    np.testing.assert_allclose(scan.ranges, 2.007 + 0.01 * np.arange(181), atol=1e-5)
    assert scan.angle_max == pytest.approx(math.pi / 2, abs=1e-6)
    odom, _ = messages['/odom'][7]
    assert odom.pose.pose.position.x == pytest.approx(0.35, abs=1e-6)
    assert 2.0 * math.atan2(odom.pose.pose.orientation.z, odom.pose.pose.orientation.w) == pytest.approx(0.07, abs=1e-6)
    transform = messages['/tf'][7][0].transforms[0]
    assert (transform.header.frame_id, transform.child_frame_id) == ('odom', 'base_link')
    mounting = messages['/tf_static'][0][0].transforms[0]
    assert (mounting.child_frame_id, mounting.transform.translation.x) == ('laser', pytest.approx(0.2))
    assert messages['/reference_pose'][7][0].pose.position.x == pytest.approx(0.36, abs=1e-6)


def test_window_keeps_the_static_transform_and_only_the_chosen_seconds(tmp_path):
    out = tmp_path / 'window.bag'
    counts = write_bag(open_dataset(carmen_log(tmp_path)), out, start=0.5, duration=0.75)
    stamps = [stamp for _, stamp in read_back(out)['/scan']]
    assert stamps == pytest.approx([100.5, 100.6, 100.7, 100.8, 100.9, 101.0, 101.1, 101.2][:len(stamps)])
    assert len(stamps) == 8
    assert counts['/tf_static'] == 1


@pytest.mark.skipif(not RAWLOG.exists(), reason='real recordings not found in %s' % DATA)
def test_rawlog_to_bag_matches_the_converted_bag_beside_it(tmp_path):
    out = tmp_path / 'rawlog.bag'
    write_bag(open_dataset(RAWLOG), out)
    ours, theirs = read_back(out), read_back(FIGURE8_BAG)
    for topic in ('/scan', '/odom'):
        assert len(ours[topic]) == len(theirs[topic])
    for (mine, _), (reference, _) in zip(ours['/scan'], theirs['/scan']):
        assert mine.header.stamp.to_sec() == pytest.approx(reference.header.stamp.to_sec(), abs=1e-6)
        np.testing.assert_allclose(mine.ranges, reference.ranges, atol=1e-6)
    for (mine, _), (reference, _) in zip(ours['/odom'], theirs['/odom']):
        assert mine.pose.pose.position.x == pytest.approx(reference.pose.pose.position.x, abs=1e-5)
        assert mine.pose.pose.position.y == pytest.approx(reference.pose.pose.position.y, abs=1e-5)


@pytest.mark.skipif(not FIGURE8_BAG.exists(), reason='real recordings not found in %s' % DATA)
def test_bag_topic_selection_and_remapping(tmp_path):
    out = tmp_path / 'selected.bag'
    source = open_dataset(FIGURE8_BAG, topics=['/scan', 'tf_static'], remappings={'/scan': '/front/scan'})
    counts = write_bag(source, out, duration=10.0)
    assert set(counts) == {'/front/scan', '/tf_static'}
    assert 8 <= counts['/front/scan'] <= 11, 'about 1 Hz keyframes over 10 s'
    with pytest.raises(DatasetError, match='no topic /nothing'):
        open_dataset(FIGURE8_BAG, topics=['/nothing'])
