#!/usr/bin/env python3
"""rostest node: the detector hands odom -> base_link over to a wheel-odometry node that starts late,
and waits a little for the wheel odometry of each scan's stamp.

The detector runs with publish_tf true. A robot drives along x at 0.15 m/s through the synthetic
room; the test publishes its scans at 40 Hz, each stamped when published. In turn:
1. no wheel odometry (3 s): the detector publishes odom -> base_link itself;
2. the test starts publishing the wheel odometry (exact), each transform 30 ms after the scan of
   its stamp, as a driver and an odometry node do on their own clocks (5 s).
Asserts that the detector published the transform in phase 1 and stopped within 1 s of phase 2,
warned once naming the new publisher, says so in its diagnostics, used the wheel odometry of every
scan once it had taken over (no "no TF" warning: the transform arrives after the scan, and the
detector waited for it), put laser_odom on the wheels' frame, answered nearly every scan, and
logged no error. About 15 s.
"""
import os
import sys
import threading
import time
import unittest

import rospy
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (LiveDrive, ScanStream, TransformRecorder, make_scan, run_test_node,  # noqa: E402
                              wait_for_detector)

PHASES = (('no wheel odometry', 3.0), ('wheel odometry started', 5.0))
HANDOVER_TIME = 1.0       # s after the wheel odometry starts, the detector no longer publishes TF
WHEELS_LATE = 0.03        # s from a scan to its wheel odometry (the detector waits up to tf_wait, 0.1 s)


class DetectorTfHandover(unittest.TestCase, LiveDrive):

    ROBOT_SPEED = 0.15        # m/s along x
    ROBOT_START_X = -1.0      # m; 8 s later it is at x = 0.2

    @classmethod
    def setUpClass(cls):
        cls.senders = TransformRecorder()
        cls.wheels_on = False
        cls.watch_detector(diagnostics=True)
        cls.stream = ScanStream(lambda stamp, _: make_scan(stamp, cls.true_x(stamp)),
                                after_scan=[cls.publish_wheels])
        wait_for_detector(cls.stream, cls.wheels)
        cls.drive_through(PHASES)
        time.sleep(1.5)  # the answers to the last scans, and a diagnostics update

    @classmethod
    def begin_phase(cls, name):
        cls.wheels_on = name == 'wheel odometry started'

    @classmethod
    def publish_wheels(cls, stamp):
        """The wheel odometry of the scan at `stamp`, WHEELS_LATE after the scan."""
        if cls.wheels_on:
            threading.Timer(WHEELS_LATE, cls.wheels.publish, (stamp, cls.true_x(stamp))).start()

    def detector_transforms(self):
        return self.senders.stamps_from_others_than(rospy.get_name())

    def test_answers_every_phase(self):
        for index, (name, _) in enumerate(PHASES):
            self.assert_answered(self.outputs, self.stamps_of(index), name)

    def test_published_tf_until_the_wheel_odometry_came(self):
        published = self.detector_transforms()
        wheels_start = self.phase_starts[1]
        self.assertGreater(len([stamp for stamp in published if stamp < wheels_start]), 20,
                           'the detector did not publish odom -> base_link without wheel odometry')
        late = [stamp.to_sec() for stamp in published if (stamp - wheels_start).to_sec() > HANDOVER_TIME]
        self.assertEqual(late, [], 'the detector still published odom -> base_link %.1f s after the wheel '
                         'odometry started' % HANDOVER_TIME)

    def test_handover_warned_once_and_in_diagnostics(self):
        self.assertEqual(self.outputs.log_count(Log.WARN, 'is now also published by %s' % rospy.get_name()), 1)
        self.assertEqual(self.diagnostics.values.get('TF owner'), 'another node')
        self.assertEqual(self.diagnostics.values.get('TF handed over to'), rospy.get_name())

    def test_wheel_odometry_used_though_it_comes_after_the_scan(self):
        self.assertEqual(self.outputs.log_count(Log.WARN, 'no TF odom -> base_link'), 0)

    def test_laser_odom_on_the_wheels_after_the_handover(self):
        settled = self.phase_starts[1] + rospy.Duration(HANDOVER_TIME)
        odometry = [message for message in self.outputs.odometry_by_stamp() if message.header.stamp > settled]
        self.assert_odometry_on_the_robot(odometry, tolerance=0.05)

    def test_outputs_finite_and_no_error(self):
        self.assert_outputs_finite(self.outputs)
        self.assertEqual(self.outputs.errors(), [])


if __name__ == '__main__':
    run_test_node('detector_tf_handover', DetectorTfHandover)
