"""Live mode's pacing, on the simulated wall clock of test/python/conftest.py (fixtures `wall` and
`recorder`): /clock runs at the requested multiple of real time, scans follow their sweep, and a
machine that falls behind catches up without /clock ever running ahead."""
import pytest

pytest.importorskip('rospy', reason='rospy not importable: source devel/setup.bash')
pytest.importorskip('laser_moving_obstacles.msg', reason='messages not generated: source devel/setup.bash')

from laser_moving_obstacles.sim.live_node import LiveSimulator  # noqa: E402
from laser_moving_obstacles.sim.ros_messages import SCAN_TOPIC  # noqa: E402
from laser_moving_obstacles.sim.world_file import load_world  # noqa: E402

TIME_ORIGIN = 1.0  # s, the simulated time of the first /clock


@pytest.fixture(scope='module')
def world():
    return load_world('table2_ten_objects')


class ScanLog:
    """Takes the place of the scan publisher: keeps each scan's stamp and the /clock at the time it
    is published (the simulator reuses one LaserScan), and may make each scan cost wall time."""

    def __init__(self, wall, recorder, cost=0.0):
        self.wall, self.recorder, self.cost = wall, recorder, cost
        self.published = []  # (scan stamp, /clock), s

    def publish(self, message):
        self.wall.now += self.cost
        self.published.append((message.header.stamp.to_sec(), self.recorder.clock.to_sec()))


def run_live(world, wall, recorder, rate, scan_cost=0.0, duration=0.5):
    """Runs the live simulator for `duration` s of simulated time; returns its ScanLog."""
    scans = ScanLog(wall, recorder, scan_cost)

    def publisher_factory(name, message_class, latch):
        publisher = recorder.factory(name, message_class, latch)  # notes the latch of every topic
        return scans if name == SCAN_TOPIC else publisher

    LiveSimulator(world, seed=2, rate=rate, time_origin=TIME_ORIGIN, duration=duration,
                  publisher_factory=publisher_factory, sleep=wall.sleep, monotonic=wall.monotonic,
                  is_shutdown=lambda: False).run()
    return scans


def clock_ticks(recorder):
    """(simulated s since the first /clock, wall s) of every /clock published."""
    return [(message.clock.to_sec() - TIME_ORIGIN, wall_time)
            for _, message, wall_time, _ in recorder.messages('/clock')]


def sweeps_ended(recorder, scan_time):
    """How many scans' sweeps ended by the last /clock."""
    return int((clock_ticks(recorder)[-1][0] + 1e-9) / scan_time)


@pytest.mark.parametrize('rate', [1.0, 4.0])
def test_clock_advances_at_the_requested_rate(world, wall, recorder, rate):
    run_live(world, wall, recorder, rate)
    ticks = clock_ticks(recorder)
    assert len(ticks) > 90
    for simulated, wall_time in ticks:
        assert wall_time == pytest.approx(simulated / rate, abs=1e-9)
    assert ticks[-1][0] == pytest.approx(0.5, abs=0.006)


def test_each_scan_follows_its_sweep_25_ms_apart(world, wall, recorder):
    scans = run_live(world, wall, recorder, 2.0)
    scan_time = world.scanner.scan_time
    assert len(scans.published) == sweeps_ended(recorder, scan_time) >= 19, 'about 0.5 s of 40 Hz scans'
    stamps = [stamp for stamp, _ in scans.published]
    assert [b - a for a, b in zip(stamps, stamps[1:])] == pytest.approx([0.025] * (len(stamps) - 1), abs=1e-6)
    for stamp, clock in scans.published:
        assert clock >= stamp + scan_time - 1e-9, 'published once /clock passed the sweep'
    assert recorder.latched['/tf_static'] and not recorder.latched[SCAN_TOPIC]


def test_a_machine_that_falls_behind_catches_up_without_running_ahead(world, wall, recorder):
    # Each scan costs the machine twice its period: it falls behind, and /clock with it.
    scans = run_live(world, wall, recorder, 1.0, scan_cost=0.05)
    for simulated, wall_time in clock_ticks(recorder):
        assert simulated <= wall_time + 1e-9, '/clock never runs ahead of real time'
    assert len(scans.published) == sweeps_ended(recorder, world.scanner.scan_time), 'no scan is dropped'
    assert wall.slept < 0.1, 'it published without sleeping while behind'
