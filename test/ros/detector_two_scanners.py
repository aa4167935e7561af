#!/usr/bin/env python3
"""rostest node: two scanners on one robot, a detector each in one manager (launch/two_scanners.launch),
one odometry.

A robot drives along x at 0.15 m/s through the synthetic room, with no wheel odometry; the test
publishes a front scanner's scans (frame laser, 0.2 m ahead of base_link) on /front_scan and a
rear one's (frame laser_rear, 0.2 m behind, facing back) on /rear_scan, each at 40 Hz, the rear
half a period after the front, for 8 s. Asserts that both detectors answer nearly every scan of
their own scanner; that the front one owns odom -> base_link and the rear one uses it (their
diagnostics); that odom -> base_link is published once per front scan, not per scan of both; and
that both laser_odom follow the robot within 0.1 m and agree with each other within 5 cm.
About 15 s."""
import bisect
import os
import sys
import time
import unittest

import rospy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (FRONT_MOUNTING, REAR_MOUNTING, SCAN_PERIOD, DetectorDiagnostics,  # noqa: E402
                              DetectorOutputs, LiveOutputChecks, ScanStream, TransformRecorder, make_scan,
                              planar_distance, run_test_node, scanner_ranges)

ROBOT_SPEED = 0.15     # m/s along x
ROBOT_START_X = -1.0   # m
STREAM_SECONDS = 8.0
MAX_DISAGREEMENT = 0.05  # m between the two laser_odom at nearly the same time


class DetectorTwoScanners(unittest.TestCase, LiveOutputChecks):

    @classmethod
    def setUpClass(cls):
        cls.front = DetectorOutputs('/front/moving_obstacle_detector', namespace='/front')
        cls.rear = DetectorOutputs('/rear/moving_obstacle_detector', namespace='/rear')
        cls.front_diagnostics = DetectorDiagnostics('/front/moving_obstacle_detector')
        cls.rear_diagnostics = DetectorDiagnostics('/rear/moving_obstacle_detector')
        cls.odometry_transforms = TransformRecorder()
        cls.front_stream = ScanStream(lambda stamp, _: cls.scan(stamp, 'laser', FRONT_MOUNTING), topic='/front_scan')
        cls.rear_stream = ScanStream(lambda stamp, _: cls.scan(stamp, 'laser_rear', REAR_MOUNTING), topic='/rear_scan')
        for stream in (cls.front_stream, cls.rear_stream):
            if not stream.wait_for_subscriber():
                raise AssertionError('a detector never subscribed to %s' % stream.publisher.name)
        time.sleep(0.5)
        cls.start = rospy.Time.now()
        cls.front_stream.start()
        time.sleep(SCAN_PERIOD / 2.0)
        cls.rear_stream.start()
        time.sleep(STREAM_SECONDS)
        cls.front_stream.stop()
        cls.rear_stream.stop()
        time.sleep(1.5)

    @classmethod
    def true_x(cls, stamp):
        return ROBOT_START_X + ROBOT_SPEED * (stamp - cls.start).to_sec()

    @classmethod
    def scan(cls, stamp, frame, mounting):
        return make_scan(stamp, frame_id=frame, ranges=scanner_ranges(cls.true_x(stamp), mounting))

    def test_each_detector_answers_its_scanner(self):
        self.assert_answered(self.front, self.front_stream.stamps(), 'front')
        self.assert_answered(self.rear, self.rear_stream.stamps(), 'rear')

    def test_one_owner_of_the_odometry(self):
        self.assertEqual(self.front_diagnostics.values.get('TF owner'), 'this node')
        self.assertEqual(self.rear_diagnostics.values.get('TF owner'), 'another node')
        front_stamps = set(self.front_stream.stamps())
        published = self.odometry_transforms.stamps()
        from_rear_scans = [stamp for stamp in published if stamp not in front_stamps]
        self.assertEqual(from_rear_scans, [], 'odom -> base_link published at rear scans')
        self.assertGreater(len(published), 0.5 * len(front_stamps))

    def test_both_follow_the_robot_and_agree(self):
        front = self.front.odometry_by_stamp()
        rear = self.rear.odometry_by_stamp()
        # Both start where base_link was at their first scans, half a period apart.
        start_x = self.true_x(front[0].header.stamp)
        self.assert_odometry_follows(front, lambda stamp: self.true_x(stamp) - start_x)
        self.assert_odometry_follows(rear, lambda stamp: self.true_x(stamp) - start_x, tolerance=0.1)
        front_stamps = [message.header.stamp for message in front]
        worst = 0.0
        for message in rear:
            index = min(bisect.bisect_left(front_stamps, message.header.stamp), len(front) - 1)
            nearest = front[index]
            motion = ROBOT_SPEED * abs((nearest.header.stamp - message.header.stamp).to_sec())
            worst = max(worst, planar_distance(nearest.pose.pose.position, message.pose.pose.position) - motion)
        print('largest disagreement of the two laser_odom: %.4f m' % worst)
        self.assertLess(worst, MAX_DISAGREEMENT)

    def test_no_error(self):
        self.assertEqual(self.front.errors() + self.rear.errors(), [])


if __name__ == '__main__':
    run_test_node('detector_two_scanners', DetectorTwoScanners)
