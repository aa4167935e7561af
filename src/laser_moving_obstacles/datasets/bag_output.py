"""Conversion of a message source to a bag."""
import rosbag

from .time_window import TimeWindow


def latched_header(topic, message):
    """Connection header of a latched topic (rosbag needs the full header once one is given)."""
    return {'topic': topic, 'type': message._type, 'md5sum': message._md5sum,
            'message_definition': message._full_text, 'latching': '1'}


def write_bag(source, output_path, start=0.0, duration=None):
    """Writes the messages of ``source`` within the window to ``output_path``; returns the number
    of messages per topic. Latched topics (static TF) are written as latched connections, so
    ``rosbag play`` latches them too."""
    window = TimeWindow(start, duration, source.latched_topics)
    counts = {}
    with rosbag.Bag(str(output_path), 'w', compression=rosbag.Compression.BZ2) as bag:
        for topic, message, stamp in window.select(source.messages()):
            header = latched_header(topic, message) if topic in source.latched_topics else None
            bag.write(topic, message, stamp, connection_header=header)
            counts[topic] = counts.get(topic, 0) + 1
    return counts
