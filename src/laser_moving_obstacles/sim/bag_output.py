"""Offline generation: runs a Simulator and writes its topics to a bag as fast as it can."""
import time

from laser_moving_obstacles.ros_output import STATIC_TF_TOPIC, absolute_name, write_messages

from .ros_messages import FrameNames, MessageFactory
from .simulation import Simulator


def write_bag(world, path, duration, seed=0, frames=None, time_origin=1.0, batch_size=16):
    """Simulates duration seconds of world into the bag at path; returns (scans, seconds taken).
    Topics as published live (without /clock); message times equal header stamps; /tf_static
    (latched) is written once at the start. Scans are simulated batch_size at a time (the
    result does not depend on it)."""
    simulator = Simulator(world, seed)
    begin = time.perf_counter()
    times = simulator.scan_times(duration)
    messages = _simulated_messages(world, simulator, times, frames or FrameNames(), time_origin, batch_size)
    write_messages(path, messages)
    return len(times), time.perf_counter() - begin


def _simulated_messages(world, simulator, times, frames, time_origin, batch_size):
    """(topic, message, stamp) of the scans at ``times``, in the order they are written."""
    factory = MessageFactory(world.scanner, frames, time_origin, len(world.static_objects))
    for first in range(0, len(times), batch_size):
        for frame in simulator.step_batch(times[first:first + batch_size]):
            stamp = factory.stamp(frame)
            if first == 0 and frame.stamp == times[0]:
                yield STATIC_TF_TOPIC, factory.static_transforms(frame, world.mount), stamp
            for topic, message in factory.messages(frame):
                yield absolute_name(topic), message, stamp
