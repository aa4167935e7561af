"""Live mode: publishes the simulation on ROS topics with /clock, paced to a multiple of real time."""
import time

import rospy
from rosgraph_msgs.msg import Clock
from tf2_msgs.msg import TFMessage

from laser_moving_obstacles.ros_output import STATIC_TF_TOPIC

from .ros_messages import TOPIC_TYPES, MessageFactory
from .simulation import Simulator
from .stamps import ros_time


class LiveSimulator:
    """Publishes /clock every clock_step seconds of simulated time and each scan once simulated
    time has passed its sweep, at rate times real time. When the machine cannot keep up, it
    publishes without sleeping until it has caught up. `publisher_factory(name, message_class,
    latch)`, `sleep`, `monotonic` and `is_shutdown` default to rospy's and the time module's."""

    def __init__(self, world, seed=0, rate=1.0, frames=None, time_origin=1.0, clock_step=0.005,
                 duration=None, publisher_factory=None, sleep=time.sleep, monotonic=time.monotonic,
                 is_shutdown=None):
        self.world = world
        self.rate = rate
        self.clock_step = clock_step
        self.duration = duration
        self.simulator = Simulator(world, seed)
        self.factory = MessageFactory(world.scanner, frames, time_origin, len(world.static_objects))
        make_publisher = publisher_factory or self._rospy_publisher
        self.clock_publisher = make_publisher('/clock', Clock, False)
        self.static_publisher = make_publisher(STATIC_TF_TOPIC, TFMessage, True)
        self.publishers = {topic: make_publisher(topic, data_class, False)
                           for topic, data_class in TOPIC_TYPES.items()}
        self.sleep = sleep
        self.monotonic = monotonic
        self.is_shutdown = is_shutdown or rospy.is_shutdown

    @staticmethod
    def _rospy_publisher(name, message_class, latch):
        return rospy.Publisher(name, message_class, queue_size=1 if latch else 10, latch=latch)

    def run(self):
        """Runs until shutdown (or duration seconds of simulated time)."""
        scan_time = self.world.scanner.scan_time
        next_scan = 0
        sim_time = 0.0
        wall_start = self.monotonic()
        while not self.is_shutdown():
            if self.duration is not None and sim_time > self.duration:
                break
            delay = wall_start + sim_time / self.rate - self.monotonic()
            if delay > 0:
                self.sleep(delay)
            clock = Clock(ros_time(self.factory.time_origin + sim_time))
            self.clock_publisher.publish(clock)
            while (next_scan + 1) * scan_time <= sim_time + 1e-9:
                frame = self.simulator.step(next_scan * scan_time)
                if next_scan == 0:
                    self.static_publisher.publish(self.factory.static_transforms(frame, self.world.mount))
                for topic, message in self.factory.messages(frame):
                    self.publishers[topic].publish(message)
                next_scan += 1
            sim_time += self.clock_step
