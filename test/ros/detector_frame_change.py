#!/usr/bin/env python3
"""rostest node: the scanner's frame_id changes mid-stream and the detector keeps running, its
outputs finite and laser_odom continuous.

A robot drives along x at 0.15 m/s through the synthetic room. The test publishes its scans at
40 Hz, each stamped when published, from the front scanner ('laser', 0.2 m ahead) and, every 3 s in
turn, from the rear one ('laser_rear', 0.2 m behind, facing back; the .test publishes both
mountings), and before each scan its wheel odometry (TF odom -> base_link) with a 20 % scale error:
the wheels drift ahead of the robot by 3 cm a second. A detector that re-anchored its odometry to
the wheels on a frame change would jump by their accumulated drift (0.09 m at the first change,
0.45 m at the last); it must restart from base_link's current pose instead. Asserts that it
answers nearly every scan of every stretch without an interruption, that no output is NaN or
infinite, that laser_odom never jumps and stays within 0.1 m of the robot, that each answer's
sensor_pose is its scan's mounting, that each change is warned about once, and that it logged no
error. About 20 s.
"""
import os
import sys
import time
import unittest

from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (FRONT_MOUNTING, REAR_MOUNTING, LiveDrive, ScanStream, make_scan,  # noqa: E402
                              run_test_node, scanner_ranges, wait_for_detector)

WHEEL_SCALE = 1.20       # the wheel odometry's travel over the robot's
STRETCH = 3.0            # s on one frame before the next change
SCANNERS = (('laser', FRONT_MOUNTING), ('laser_rear', REAR_MOUNTING)) * 3   # in turn: five changes


class DetectorFrameChange(unittest.TestCase, LiveDrive):

    ROBOT_SPEED = 0.15       # m/s along x
    ROBOT_START_X = -1.5     # m; 18 s later at x = 1.2, the rear scanner clear of the west wall

    @classmethod
    def setUpClass(cls):
        cls.watch_detector()
        cls.scanner = SCANNERS[0]
        cls.mounting_of = {}   # stamp -> the mounting of the scanner that took the scan
        cls.stream = ScanStream(cls.scan_at, before_scan=[cls.publish_wheels])
        wait_for_detector(cls.stream, cls.wheels)
        cls.drive_through([(scanner, STRETCH) for scanner in SCANNERS])   # a phase a stretch
        time.sleep(0.5)  # the answers to the last scans

    @classmethod
    def begin_phase(cls, scanner):
        cls.scanner = scanner

    @classmethod
    def publish_wheels(cls, stamp):
        cls.wheels.publish(stamp, cls.ROBOT_START_X + WHEEL_SCALE * (cls.true_x(stamp) - cls.ROBOT_START_X))

    @classmethod
    def scan_at(cls, stamp, _):
        frame, mounting = cls.scanner
        cls.mounting_of[stamp] = mounting
        return make_scan(stamp, frame_id=frame, ranges=scanner_ranges(cls.true_x(stamp), mounting))

    def test_answers_every_stretch(self):
        # The scans published during a stretch on one frame (the first few scans of the next frame may
        # fall in it: the frame is read when a scan is built).
        for stretch, (frame, _) in enumerate(SCANNERS):
            self.assert_answered(self.outputs, self.stamps_of(stretch), 'stretch %d on %s' % (stretch, frame))

    def test_outputs_finite(self):
        self.assert_outputs_finite(self.outputs)

    def test_laser_odom_continuous_and_on_the_robot(self):
        self.assert_odometry_on_the_robot(self.outputs.odometry_by_stamp())

    def test_sensor_pose_is_the_scans_mounting(self):
        self.assert_sensor_mounted(self.outputs, self.stream.stamps(), self.mounting_of.get)

    def test_each_change_warned_once(self):
        changes = len(SCANNERS) - 1
        warned = self.outputs.log_count(Log.WARN, 'scan frame changed to')
        self.assertEqual(warned, changes)
        self.assertEqual(self.outputs.errors(), [])


if __name__ == '__main__':
    run_test_node('detector_frame_change', DetectorFrameChange)
