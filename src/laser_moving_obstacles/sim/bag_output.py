"""Offline generation: runs a Simulator and writes its topics to a bag as fast as it can."""
import time

import numpy as np
import rosbag

from .ros_messages import MessageFactory
from .simulation import Simulator


def _latched_header(message):
    return {'topic': '/tf_static', 'type': message._type, 'md5sum': message._md5sum,
            'message_definition': message._full_text, 'latching': '1'}


def write_bag(world, path, duration, seed=0, frames=None, time_origin=1.0, namespace=''):
    """Simulates duration seconds of world into the bag at path; returns (scans, seconds taken).
    Message times equal header stamps; /tf_static (latched) is written once at the start."""
    simulator = Simulator(world, seed)
    factory = MessageFactory(world.scanner, frames, time_origin)
    prefix = namespace.rstrip('/') + '/' if namespace else '/'
    mount = np.array([world.mount.x, world.mount.y, world.mount.yaw])
    begin = time.perf_counter()
    times = simulator.scan_times(duration)
    with rosbag.Bag(path, 'w') as bag:
        for k, scenario_time in enumerate(times):
            frame = simulator.step(scenario_time)
            stamp = factory.stamp(frame)
            if k == 0:
                static = factory.static_transforms(frame, mount)
                bag.write('/tf_static', static, stamp, connection_header=_latched_header(static))
            for topic, message in factory.messages(frame):
                bag.write(topic if topic.startswith('/') else prefix + topic, message, stamp)
    return len(times), time.perf_counter() - begin
