"""Selection of a time window of a message stream (start offset and duration, in seconds)."""


# s, stamps within this of a window edge count as inside (stamps read from text lose the last digits).
EDGE_TOLERANCE = 1e-6


class TimeWindow:
    """Keeps the messages stamped within [first + start, first + start + duration]; latched topics
    (static TF) always pass, so a window that starts late still has the sensor mountings."""

    def __init__(self, start=0.0, duration=None, latched_topics=('/tf_static',)):
        if start < 0.0:
            raise ValueError('start offset must be >= 0 s, got %g' % start)
        if duration is not None and duration <= 0.0:
            raise ValueError('duration must be > 0 s, got %g' % duration)
        self.start = start
        self.duration = duration
        self.latched_topics = set(latched_topics)

    def select(self, messages):
        first = None
        for topic, message, stamp in messages:
            if first is None:
                first = stamp
            if topic in self.latched_topics:
                yield topic, message, stamp
                continue
            offset = (stamp - first).to_sec()
            if offset < self.start - EDGE_TOLERANCE:
                continue
            if self.duration is not None and offset > self.start + self.duration + EDGE_TOLERANCE:
                return
            yield topic, message, stamp

