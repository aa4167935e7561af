"""Offline generation: runs a Simulator and writes its topics to a bag as fast as it can."""
import time

import numpy as np
import rosbag
from laser_moving_obstacles.msg import MovingObstacleArray

from .ground_truth_serialization import GroundTruthSerializer
from .ros_messages import GROUND_TRUTH_OBSTACLES_TOPIC, FrameNames, MessageFactory
from .simulation import Simulator


def _latched_header(message):
    return {'topic': '/tf_static', 'type': message._type, 'md5sum': message._md5sum,
            'message_definition': message._full_text, 'latching': '1'}


def write_bag(world, path, duration, seed=0, frames=None, time_origin=1.0, batch_size=16):
    """Simulates duration seconds of world into the bag at path; returns (scans, seconds taken).
    Topics as published live (without /clock); message times equal header stamps; /tf_static
    (latched) is written once at the start. Scans are simulated batch_size at a time (the
    result does not depend on it)."""
    frames = frames or FrameNames()
    simulator = Simulator(world, seed)
    factory = MessageFactory(world.scanner, frames, time_origin)
    truth_serializer = GroundTruthSerializer(world.static_objects, frames.world, time_origin)
    truth_topic = '/' + GROUND_TRUTH_OBSTACLES_TOPIC
    truth_type = (MovingObstacleArray._type, None, MovingObstacleArray._md5sum, None, MovingObstacleArray)
    mount = np.array([world.mount.x, world.mount.y, world.mount.yaw])
    begin = time.perf_counter()
    times = simulator.scan_times(duration)
    with rosbag.Bag(path, 'w') as bag:
        for first in range(0, len(times), batch_size):
            for frame in simulator.step_batch(times[first:first + batch_size]):
                stamp = factory.stamp(frame)
                if first == 0 and frame.stamp == times[0]:
                    static = factory.static_transforms(frame, mount)
                    bag.write('/tf_static', static, stamp, connection_header=_latched_header(static))
                for topic, message in factory.messages(frame, with_ground_truth_obstacles=False):
                    bag.write(topic if topic.startswith('/') else '/' + topic, message, stamp)
                raw = (truth_type[0], truth_serializer.serialize(frame), truth_type[2], None, truth_type[4])
                bag.write(truth_topic, raw, stamp, raw=True)
    return len(times), time.perf_counter() - begin
