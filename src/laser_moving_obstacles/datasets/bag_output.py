"""Conversion of a message source to a bag."""
import rosbag

from laser_moving_obstacles.ros_output import write_messages

from .time_window import TimeWindow


def write_bag(source, output_path, start=0.0, duration=None):
    """Writes the messages of ``source`` within the window to ``output_path`` (bz2-compressed);
    returns the number of messages per topic. Latched topics (static TF) are written as latched
    connections, so ``rosbag play`` latches them too."""
    window = TimeWindow(start, duration, source.latched_topics)
    return write_messages(output_path, window.select(source.messages()), source.latched_topics,
                          compression=rosbag.Compression.BZ2)
