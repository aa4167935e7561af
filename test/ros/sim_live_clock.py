#!/usr/bin/env python3
"""rostest node: the live simulator publishes /clock advancing at the requested rate (~rate,
times real time), scans stamped 25 ms apart on simulated time, and ground truth and TF with the
same stamps."""
import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from laser_moving_obstacles.msg import GroundTruthObjectArray
from laser_moving_obstacles.sim.world_file import load_world
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan


class Recorder:
    """Keeps (wall time, message) of one topic."""

    def __init__(self, topic, data_class):
        self.lock = threading.Lock()
        self.items = []
        self.subscriber = rospy.Subscriber(topic, data_class, self.callback, queue_size=200)

    def callback(self, message):
        with self.lock:
            self.items.append((time.monotonic(), message))

    def messages(self):
        with self.lock:
            return list(self.items)


class LiveSimulatorTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('sim_live_clock_test')
        cls.duration = rospy.get_param('~listen_duration', 4.0)
        cls.rate = rospy.get_param('~rate', 1.0)
        cls.world = load_world(rospy.get_param('~world'))
        cls.clock = Recorder('/clock', Clock)
        cls.scan = Recorder('scan', LaserScan)
        cls.truth = Recorder('ground_truth/obstacles', GroundTruthObjectArray)
        cls.odom = Recorder('odom', Odometry)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        deadline = time.monotonic() + 15.0
        while not cls.scan.messages() and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(cls.duration)

    def test_clock_advances_at_the_requested_rate(self):
        ticks = self.clock.messages()
        self.assertGreater(len(ticks), 100)
        stamps = [m.clock.to_sec() for _, m in ticks]
        self.assertTrue(all(b > a for a, b in zip(stamps, stamps[1:])), 'clock must increase')
        wall = ticks[-1][0] - ticks[0][0]
        simulated = stamps[-1] - stamps[0]
        self.assertAlmostEqual(simulated / wall, self.rate, delta=0.1 * self.rate)

    def test_scans_every_25_ms_of_simulated_time(self):
        scans = [m for _, m in self.scan.messages()]
        self.assertGreater(len(scans), 0.8 * 40 * self.rate * self.duration)
        stamps = [m.header.stamp.to_sec() for m in scans]
        steps = [b - a for a, b in zip(stamps, stamps[1:])]
        for step in steps:
            self.assertAlmostEqual(step, 0.025, delta=1e-6)
        self.assertEqual(len(scans[0].ranges), 1081)
        self.assertEqual(scans[0].header.frame_id, 'laser')

    def test_ground_truth_and_odometry_share_the_scan_stamps(self):
        scan_stamps = {m.header.stamp for _, m in self.scan.messages()}
        truth = self.truth.messages()
        odom = self.odom.messages()
        self.assertGreater(len(truth), 100)
        matched = sum(1 for _, m in truth if m.header.stamp in scan_stamps)
        self.assertGreater(matched, 0.9 * len(truth))
        self.assertGreater(sum(1 for _, m in odom if m.header.stamp in scan_stamps), 0.9 * len(odom))
        ids = {o.id for o in truth[-1][1].objects}
        self.assertLessEqual({o.id for o in self.world.static_objects}, ids)

    def test_tf_chain_from_odom_to_laser(self):
        # The newest scan whose odometry has arrived too (odom follows its scan).
        odom_by_stamp = {m.header.stamp: m for _, m in self.odom.messages()}
        stamps = [m.header.stamp for _, m in self.scan.messages() if m.header.stamp in odom_by_stamp]
        self.assertGreater(len(stamps), 0, 'no odometry for any scan')
        latest = stamps[-1]
        transform = self.tf_buffer.lookup_transform('odom', 'laser', latest, rospy.Duration(2.0))
        # laser in odom = odometry pose composed with the nominal mounting
        odom = odom_by_stamp[latest]
        yaw = 2 * math.atan2(odom.pose.pose.orientation.z, odom.pose.pose.orientation.w)
        expected_x = odom.pose.pose.position.x + self.world.mount.x * math.cos(yaw) - self.world.mount.y * math.sin(yaw)
        self.assertAlmostEqual(transform.transform.translation.x, expected_x, delta=1e-6)


if __name__ == '__main__':
    rostest.rosrun('laser_moving_obstacles', 'sim_live_clock', LiveSimulatorTest)
