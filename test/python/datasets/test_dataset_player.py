"""Live replay timing with a simulated wall clock (the `wall` and `recorder` fixtures of
test/python/conftest.py): rate, /clock ordering, windows, loop reset."""
import pytest
import rospy
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

from laser_moving_obstacles.datasets.player import DatasetPlayer, live_topic_name
from laser_moving_obstacles.datasets.source import MessageSource


def scan_source(count=11, period=0.1, start=50.0):
    def messages():
        yield '/tf_static', TFMessage(), rospy.Time.from_sec(start)
        for index in range(count):
            scan = LaserScan()
            scan.header.seq = index
            stamp = rospy.Time.from_sec(start + period * index)
            scan.header.stamp = stamp
            yield '/scan', scan, stamp
    return MessageSource('test', 'test', messages)


def make_player(wall, recorder, passes=1, **options):
    logged = []
    player = DatasetPlayer(scan_source(), publisher_factory=recorder.factory, sleep=wall.sleep,
                           monotonic=wall.monotonic, is_shutdown=lambda: player.passes >= passes,
                           log=logged.append, **options)
    return player, logged


def test_rate_scales_wall_time_and_clock_never_lags_a_message(wall, recorder):
    player, _ = make_player(wall, recorder, rate=2.0)
    player.play()
    scans = recorder.messages('scan')
    assert len(scans) == 11
    assert wall.slept == pytest.approx(1.0 / 2.0, abs=0.011), '1 s of data at rate 2'
    for _, message, _, clock in scans:
        assert clock >= message.header.stamp
    clocks = [event[1].clock.to_sec() for event in recorder.messages('/clock')]
    assert clocks == sorted(clocks)
    assert max(b - a for a, b in zip(clocks, clocks[1:])) <= 2.0 * 0.01 + 1e-9, '/clock at 100 Hz wall'
    assert recorder.latched['/tf_static'] and not recorder.latched['scan']


def test_start_and_duration_select_the_window(wall, recorder):
    player, _ = make_player(wall, recorder, start=0.3, duration=0.4)
    player.play()
    seqs = [message.header.seq for _, message, _, _ in recorder.messages('scan')]
    assert seqs == [3, 4, 5, 6, 7]
    assert wall.slept == pytest.approx(0.4, abs=0.011)
    assert recorder.messages('/clock')[0][1].clock.to_sec() == pytest.approx(50.3)


def test_loop_resets_time_to_the_start_and_resends_static_transforms(wall, recorder):
    player, logged = make_player(wall, recorder, passes=2, loop=True)
    player.play()
    assert player.passes == 2
    assert len(recorder.messages('scan')) == 22
    assert len(recorder.messages('/tf_static')) == 2
    clocks = [event[1].clock.to_sec() for event in recorder.messages('/clock')]
    backwards = [index for index, (a, b) in enumerate(zip(clocks, clocks[1:])) if b < a]
    assert len(backwards) == 1, 'time goes back exactly once, at the loop'
    assert clocks[backwards[0] + 1] == pytest.approx(50.0)
    assert logged and 'time reset' in logged[0]


def test_published_names_are_relative_except_tf(recorder):
    assert live_topic_name('/scan') == 'scan'
    assert live_topic_name('/front/scan') == 'front/scan'
    assert live_topic_name('/tf') == '/tf' and live_topic_name('/tf_static') == '/tf_static'
    with pytest.raises(ValueError):
        DatasetPlayer(scan_source(), rate=0.0, publisher_factory=recorder.factory)
