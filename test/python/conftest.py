"""Fakes shared by the tests of live publishing (dataset player, live simulator): a wall clock
that only advances when slept on, and publishers that record what they publish."""
import pytest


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
