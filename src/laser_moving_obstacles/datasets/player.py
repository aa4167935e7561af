"""Live replay of a message source with /clock: rate, start offset, duration, loop.

Each pass publishes /clock from the window's first stamp on, advancing it at ``clock_frequency``
between messages, and every message once /clock reaches its stamp. With ``loop``, every new pass is
a clean time reset: /clock jumps back to the window's first stamp, the latched static transforms are
published again and a message logs the reset, so nodes that watch for time going backwards (tf2
buffers, the detector) can clear their state. Topics are published relative (remappable), except
/tf and /tf_static.
"""
import time

import rospy
from rosgraph_msgs.msg import Clock

from .time_window import TimeWindow

ABSOLUTE_TOPICS = ('/tf', '/tf_static')


def live_topic_name(topic):
    """Bag topic name -> published name: relative unless it is a TF topic."""
    return topic if topic in ABSOLUTE_TOPICS else topic.lstrip('/')


class DatasetPlayer:
    """Plays a ``MessageSource``. ``publisher_factory``, ``sleep`` and ``monotonic`` default to
    rospy and the wall clock; tests pass their own."""

    def __init__(self, source, rate=1.0, start=0.0, duration=None, loop=False,
                 clock_frequency=100.0, publisher_factory=None, sleep=time.sleep,
                 monotonic=time.monotonic, is_shutdown=None, log=None, progress=None):
        if rate <= 0.0:
            raise ValueError('rate must be > 0, got %g' % rate)
        if clock_frequency <= 0.0:
            raise ValueError('clock frequency must be > 0 Hz, got %g' % clock_frequency)
        self.source = source
        self.rate = rate
        self.window = TimeWindow(start, duration, source.latched_topics)
        self.loop = loop
        self.clock_period = 1.0 / clock_frequency
        self.publisher_factory = publisher_factory or self._rospy_publisher
        self.sleep = sleep
        self.monotonic = monotonic
        self.is_shutdown = is_shutdown or rospy.is_shutdown
        self.log = log or rospy.loginfo
        self.publishers = {}
        self.clock_publisher = self.publisher_factory('/clock', Clock, False)
        self.passes = 0
        self.published = 0
        self.progress = progress  # a laser_moving_obstacles.progress.Progress, or None

    @staticmethod
    def _rospy_publisher(name, message_class, latch):
        return rospy.Publisher(name, message_class, queue_size=100, latch=latch)

    def _publish(self, topic, message):
        publisher = self.publishers.get(topic)
        if publisher is None:
            publisher = self.publisher_factory(live_topic_name(topic), type(message),
                                               topic in self.source.latched_topics)
            self.publishers[topic] = publisher
        publisher.publish(message)
        self.published += 1

    def _publish_clock(self, stamp):
        self.clock_publisher.publish(Clock(clock=stamp))

    def _wait_until(self, stamp, begin, wall_begin, clock_now):
        """Advances /clock in steps of the clock period until ``stamp`` is due; returns the last
        clock published."""
        while not self.is_shutdown():
            due = wall_begin + (stamp - begin).to_sec() / self.rate
            remaining = due - self.monotonic()
            if remaining <= 0.0:
                return clock_now
            step = min(remaining, self.clock_period)
            self.sleep(step)
            elapsed = (self.monotonic() - wall_begin) * self.rate
            clock_now = min(stamp, begin + rospy.Duration.from_sec(max(elapsed, 0.0)))
            self._publish_clock(clock_now)
        return clock_now

    def play_once(self):
        """One pass over the window; returns the number of messages published."""
        count_before = self.published
        begin = None
        wall_begin = None
        clock_now = None
        for topic, message, stamp in self.window.select(self.source.messages()):
            if self.is_shutdown():
                break
            if topic in self.source.latched_topics:
                self._publish(topic, message)
                continue
            if begin is None:
                begin, wall_begin, clock_now = stamp, self.monotonic(), stamp
                if self.passes > 0:
                    self.log('loop %d: time reset to %.3f s' % (self.passes, begin.to_sec()))
                self._publish_clock(begin)
            if stamp > clock_now:
                clock_now = self._wait_until(stamp, begin, wall_begin, clock_now)
                if clock_now < stamp:
                    clock_now = stamp
                    self._publish_clock(stamp)
            self._publish(topic, message)
            if self.progress is not None:
                self.progress.report('%.1f s of the recording played, %d messages' % ((stamp - begin).to_sec(),
                                                                                     self.published))
        self.passes += 1
        return self.published - count_before

    def play(self):
        """Plays once, or until shutdown with ``loop``."""
        while True:
            published = self.play_once()
            if published == 0 or not self.loop or self.is_shutdown():
                return
