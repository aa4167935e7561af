"""Opens any supported dataset as a stream of ROS messages."""
import os
from dataclasses import dataclass, field
from typing import Callable, List

from laser_moving_obstacles.ros_output import STATIC_TF_TOPIC

from .bag_source import bag_messages
from .carmen import read_carmen
from .errors import DatasetError
from .messages import log_messages
from .rawlog import read_rawlog

BAG_MAGIC = b'#ROSBAG'
CARMEN_SUFFIXES = ('.clf', '.log', '.carmen')
RAWLOG_SUFFIXES = ('.rawlog', '.rawlog.gz')


@dataclass
class MessageSource:
    """A dataset ready to replay: ``messages()`` yields (topic, message, stamp) in time order, anew
    at every call."""

    path: str
    format: str
    messages: Callable
    skipped: List = field(default_factory=list)
    latched_topics: tuple = (STATIC_TF_TOPIC,)


def detect_format(path):
    """'bag', 'carmen' or 'rawlog', from the file's first bytes and then its name."""
    path = str(path)
    try:
        with open(path, 'rb') as stream:
            head = stream.read(len(BAG_MAGIC))
    except OSError as error:
        raise DatasetError(path, '', 'cannot read: %s' % error.strerror)
    lower = path.lower()
    if head == BAG_MAGIC or lower.endswith('.bag'):
        return 'bag'
    if lower.endswith(RAWLOG_SUFFIXES):
        return 'rawlog'
    if lower.endswith(CARMEN_SUFFIXES):
        return 'carmen'
    raise DatasetError(path, '', 'unknown dataset format: expected .bag, %s or %s'
                       % (', '.join(CARMEN_SUFFIXES), ', '.join(RAWLOG_SUFFIXES)))


def open_dataset(path, topics=None, remappings=None):
    """A ``MessageSource`` for a bag (with topic selection and remapping), CARMEN log or rawlog.
    Logs are read once here, so format errors surface before anything is played."""
    path = str(path)
    if not os.path.exists(path):
        raise DatasetError(path, '', 'no such file')
    kind = detect_format(path)
    if kind == 'bag':
        # Open once to report a bad bag or a missing topic now rather than mid-replay.
        next(iter(bag_messages(path, topics, remappings)), None)
        return MessageSource(path, kind, lambda: bag_messages(path, topics, remappings))
    log = read_carmen(path) if kind == 'carmen' else read_rawlog(path)
    renamed = dict(remappings or {})

    def messages():
        for topic, message, stamp in log_messages(log):
            yield renamed.get(topic, topic), message, stamp
    return MessageSource(path, kind, messages, skipped=list(log.skipped))
