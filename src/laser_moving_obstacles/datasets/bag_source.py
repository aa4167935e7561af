"""ROS bags as a message source: topic selection and remapping."""
import struct

import rosbag

from laser_moving_obstacles.ros_output import absolute_name

from .errors import DatasetError


def parse_remappings(pairs):
    """``['/front_scan:=scan', ...]`` -> ``{'/front_scan': '/scan'}`` (names made absolute)."""
    remappings = {}
    for pair in pairs or []:
        if ':=' not in pair:
            raise ValueError('remapping %r is not FROM:=TO' % pair)
        source, target = (absolute_name(name) for name in pair.split(':=', 1))
        remappings[source] = target
    return remappings


def open_bag(path):
    """The bag at `path`, opened for reading; DatasetError naming it when it is not a readable bag
    (missing, empty, truncated, unindexed, or another kind of file)."""
    try:
        return rosbag.Bag(str(path))
    except (rosbag.ROSBagException, OSError, UnicodeDecodeError, ValueError, struct.error) as error:
        raise DatasetError(path, '', 'not a readable bag: %s' % (error.strerror if isinstance(error, OSError) and error.strerror else error))


def bag_messages(path, topics=None, remappings=None):
    """(topic, message, stamp) of a bag in time order, only ``topics`` when given (names before
    remapping), topics renamed by ``remappings``."""
    remappings = remappings or {}
    selected = [absolute_name(topic) for topic in topics] if topics else None
    with open_bag(path) as bag:
        available = set(bag.get_type_and_topic_info().topics)
        missing = [topic for topic in selected or [] if topic not in available]
        if missing:
            raise DatasetError(path, '', 'no topic %s in the bag (it has %s)'
                               % (', '.join(missing), ', '.join(sorted(available))))
        try:
            for topic, message, stamp in bag.read_messages(topics=selected):
                yield remappings.get(topic, topic), message, stamp
        except rosbag.ROSBagException as error:
            raise DatasetError(path, '', 'bag unreadable after the first messages: %s' % error)
