#!/usr/bin/env python3
"""rostest node: the detector keeps going while its TF publishers leave the graph and come back.

A robot drives along x at 0.15 m/s through the synthetic room. The test publishes its scans at
40 Hz, each stamped when published, and before each its wheel odometry (TF odom -> base_link, exact
here); a static_transform_publisher, respawned by the .test, publishes the mounting base_link ->
laser. In turn:
1. both are there (4 s);
2. the wheel odometry's publisher leaves the graph (unregistered) for 6 s: 0.9 m of travel, which
   a detector counting the outage twice would add to laser_odom when it returns;
3. it comes back, as a new publisher the detector connects to again (4 s);
4. the mounting's publisher is shut down and respawned by roslaunch 3 s later (6 s in all).
Asserts that the detector answers nearly every scan of every phase without an interruption, that
none of its outputs is NaN or infinite, that laser_odom never jumps, in particular when the wheel
odometry returns, and stays within 0.1 m of the robot, that the scanner stays 0.2 m ahead of
base_link, that the outage was noticed (warned about) without the detector taking the transform
over and that its TF listener connected to the returned publisher, and that it logged no error.
About 25 s.
"""
import os
import sys
import time
import unittest

import rosnode
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (FRONT_MOUNTING, LiveDrive, ScanStream, make_scan, node_pid,  # noqa: E402
                              run_test_node, wait_for_detector)

MOUNTING_NODE = '/laser_mounting'
# (phase, seconds); the next phase starts when the time is up.
PHASES = (('both publishers', 4.0), ('wheel odometry away', 6.0), ('wheel odometry back', 4.0),
          ('mounting publisher restarting', 6.0))


class DetectorTfOutage(unittest.TestCase, LiveDrive):

    ROBOT_SPEED = 0.15        # m/s along x
    ROBOT_START_X = -1.5      # m; 20 s later it is at x = 1.5, clear of the pillar at x = 2

    @classmethod
    def setUpClass(cls):
        cls.watch_detector(diagnostics=True)
        cls.stream = ScanStream(lambda stamp, _: make_scan(stamp, cls.true_x(stamp)),
                                before_scan=[lambda stamp: cls.wheels.publish(stamp, cls.true_x(stamp))])
        wait_for_detector(cls.stream, cls.wheels)
        cls.mounting_pids = [node_pid(MOUNTING_NODE)]
        cls.drive_through(PHASES)
        time.sleep(0.5)  # the answers to the last scans
        cls.mounting_pids.append(node_pid(MOUNTING_NODE))

    @classmethod
    def begin_phase(cls, name):
        if name == 'wheel odometry away':
            cls.wheels.leave()
        elif name == 'wheel odometry back':
            cls.wheels.come_back()
        elif name == 'mounting publisher restarting':
            rosnode.kill_nodes([MOUNTING_NODE])

    def test_answers_every_phase(self):
        for index, (name, _) in enumerate(PHASES):
            self.assert_answered(self.outputs, self.stamps_of(index), name)

    def test_outputs_finite(self):
        self.assert_outputs_finite(self.outputs)

    def test_laser_odom_continuous_and_on_the_robot(self):
        self.assert_odometry_on_the_robot(self.outputs.odometry_by_stamp())

    def test_scanner_stays_mounted(self):
        self.assert_sensor_mounted(self.outputs, self.stream.stamps(), lambda _: FRONT_MOUNTING)
        self.assertNotEqual(self.mounting_pids[0], self.mounting_pids[1], 'the mounting publisher was not restarted')

    def test_outage_noticed_and_transform_not_taken_over(self):
        self.assertGreaterEqual(self.outputs.log_count(Log.WARN, 'no TF odom -> base_link'), 1)
        self.assertGreater(self.wheels.publisher.get_num_connections(), 0,
                           "the detector's TF listener did not connect to the returned wheel odometry")
        self.assertEqual(self.diagnostics.values.get('TF owner'), 'another node')
        self.assertEqual(self.outputs.errors(), [])


if __name__ == '__main__':
    run_test_node('detector_tf_outage', DetectorTfOutage)
