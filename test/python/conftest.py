"""What the Python tests share: the package imported from the source tree when no workspace is
sourced (so the tests that need no ROS run without one), and the fakes of the tests of live
publishing (dataset player, live simulator): a wall clock that only advances when slept on, and
publishers that record what they publish."""
import os
import sys

import pytest

_SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), '..', '..', 'src'))
try:
    import laser_moving_obstacles  # noqa: F401
except ImportError:
    sys.path.insert(0, _SOURCE)


class FakeWall:
    """time.sleep and time.monotonic on a clock that only moves when slept on."""

    def __init__(self):
        self.now = 0.0
        self.slept = 0.0

    def sleep(self, seconds):
        self.now += seconds
        self.slept += seconds

    def monotonic(self):
        return self.now


class Recorder:
    """A publisher factory, factory(name, message_class, latch), whose publishers record
    (published name, message, wall time, last /clock)."""

    def __init__(self, wall):
        self.wall = wall
        self.events = []
        self.clock = None
        self.latched = {}

    def factory(self, name, message_class, latch):
        recorder = self
        self.latched[name] = latch

        class Publisher:
            def publish(self, message):
                if name == '/clock':
                    recorder.clock = message.clock
                recorder.events.append((name, message, recorder.wall.now, recorder.clock))
        return Publisher()

    def messages(self, name):
        return [event for event in self.events if event[0] == name]


@pytest.fixture
def wall():
    return FakeWall()


@pytest.fixture
def recorder(wall):
    return Recorder(wall)
