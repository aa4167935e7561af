#!/usr/bin/env python3
"""rostest node: bad LaserScans must not stop or derail the detector.

Publishes scans of a synthetic room on `scan` (a scanner 0.2 m ahead of base_link, 270 deg at
0.25 deg, 40 Hz stamps), one at a time, and waits for the detector's answer to each. Every case
sends some bad input followed by good scans and checks that the detector answers the good scans
on `moving_obstacles` and `laser_odom` with the scan's stamp and frames without a leading slash,
that laser_odom does not jump, and that the warnings on /rosout are emitted and throttled.
"""
import math
import os
import sys
import unittest

import numpy
import rospy
import tf2_ros
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (MOUNTING_X, SCAN_PERIOD, DetectorOutputs, make_scan, room_ranges,  # noqa: E402
                              run_test_node)
from laser_moving_obstacles.ros_output import planar_transform  # noqa: E402

ANSWER_TIMEOUT = 3.0         # s of wall time to wait for the detector's answer to one scan
ODOMETRY_TOLERANCE = 0.03    # m, laser_odom of a static robot between two good scans


class DetectorBadInput(unittest.TestCase):
    """Runs in name order; stamps only go forward, except where time is meant to go backwards."""

    outputs = None
    publisher = None
    next_stamp = rospy.Time(1000.0)
    robot_x = 0.0

    @classmethod
    def setUpClass(cls):
        cls.outputs = DetectorOutputs(rospy.get_param('~detector_name', '/moving_obstacle_detector'))
        cls.publisher = rospy.Publisher('scan', LaserScan, queue_size=500)
        deadline = rospy.get_time() + 20.0
        while cls.publisher.get_num_connections() == 0 and rospy.get_time() < deadline:
            rospy.sleep(0.05)
        rospy.sleep(0.5)  # let our own subscriptions connect too

    def stamp(self):
        stamp = DetectorBadInput.next_stamp
        DetectorBadInput.next_stamp = stamp + rospy.Duration(SCAN_PERIOD)
        return stamp

    def publish(self, scan, expect_answer=True):
        """Publishes a scan and waits for both outputs (or briefly for none); returns the odometry."""
        stamp = scan.header.stamp
        self.outputs.forget(stamp)
        self.publisher.publish(scan)
        deadline = rospy.get_time() + (ANSWER_TIMEOUT if expect_answer else 0.3)
        while rospy.get_time() < deadline and not rospy.is_shutdown():
            if stamp in self.outputs.obstacles and stamp in self.outputs.odometry:
                break
            rospy.sleep(0.002)
        if expect_answer:
            self.assertTrue(stamp in self.outputs.obstacles, 'no moving_obstacles for the scan at %.3f' % stamp.to_sec())
            self.assertTrue(stamp in self.outputs.odometry, 'no laser_odom for the scan at %.3f' % stamp.to_sec())
            return self.outputs.odometry[stamp]
        self.assertFalse(stamp in self.outputs.obstacles, 'the unusable scan at %.3f was answered' % stamp.to_sec())
        return None

    def publish_good(self, count, step=0.0):
        """Good scans of the robot moving `step` metres per scan along x; returns their odometry."""
        answers = []
        for _ in range(count):
            DetectorBadInput.robot_x += step
            answers.append(self.publish(make_scan(self.stamp(), self.robot_x)))
        for odometry in answers:
            self.assert_output_frames(odometry)
        return answers

    def assert_output_frames(self, odometry):
        obstacles = self.outputs.obstacles[odometry.header.stamp]
        self.assertEqual(obstacles.header.frame_id, 'odom')
        self.assertEqual(odometry.header.frame_id, 'odom')
        self.assertEqual(odometry.child_frame_id, 'base_link')
        self.assertGreater(len(obstacles.obstacles), 2, 'the room has more than two objects')

    def assert_no_jump(self, before, after, tolerance=ODOMETRY_TOLERANCE):
        a, b = before.pose.pose.position, after.pose.pose.position
        self.assertLess(math.hypot(a.x - b.x, a.y - b.y), tolerance,
                        'laser_odom jumped from (%.3f, %.3f) to (%.3f, %.3f)' % (a.x, a.y, b.x, b.y))

    def assert_no_errors(self):
        self.assertEqual(self.outputs.errors(), [], 'the detector logged errors (an exception in a callback?)')

    # The cases, in the order they run.

    def test_00_good_scans_are_answered_at_rest(self):
        answers = self.publish_good(20)
        for odometry in answers:
            self.assert_no_jump(answers[0], odometry)
        # The robot stands at the origin of odom: base_link's pose there.
        self.assertLess(math.hypot(answers[-1].pose.pose.position.x, answers[-1].pose.pose.position.y), 0.02)

    def test_01_nan_and_inf_ranges(self):
        before = self.publish_good(3)[-1]
        ranges = room_ranges(self.robot_x + MOUNTING_X, 0.0, -math.radians(135.0), math.radians(0.25), 1081)
        ranges[::7] = float('nan')
        ranges[3::11] = float('inf')
        ranges[5::13] = float('-inf')
        # Beams that see nothing inside the room, stored as +inf, stay a valid REP-117 "no return".
        holey = self.publish(make_scan(self.stamp(), ranges=ranges))
        self.assert_no_jump(before, holey)
        self.publish(make_scan(self.stamp(), ranges=numpy.full(1081, float('nan'))), expect_answer=True)
        self.publish(make_scan(self.stamp(), ranges=numpy.full(1081, float('inf'))), expect_answer=True)
        after = self.publish_good(5)
        self.assert_no_jump(before, after[-1])
        self.assert_no_errors()

    def test_02_ranges_disagree_with_the_angle_fields(self):
        before = self.publish_good(3)[-1]
        for beam_count in (900, 1200):
            scan = make_scan(self.stamp(), self.robot_x, beam_count=beam_count)
            scan.angle_max = -math.radians(135.0) + 1080 * math.radians(0.25)  # announces 1081
            self.assert_no_jump(before, self.publish(scan))
        self.assertEqual(self.outputs.log_count(Log.WARN, 'angle fields announce'), 1)
        self.assert_no_jump(before, self.publish_good(5)[-1])
        self.assert_no_errors()

    def test_03_angle_increment_zero_nan_or_negative(self):
        before = self.publish_good(3)[-1]
        # Beams listed clockwise (negative angle_increment, as some drivers do): the same room,
        # processed like any scan.
        for _ in range(3):
            clockwise = make_scan(self.stamp(), self.robot_x)
            clockwise.angle_min, clockwise.angle_max = clockwise.angle_max, clockwise.angle_min
            clockwise.angle_increment = -clockwise.angle_increment
            clockwise.ranges = list(reversed(clockwise.ranges))
            self.assert_no_jump(before, self.publish(clockwise))
        skipped_before = self.outputs.log_count(Log.WARN, 'skipped')
        for increment in (0.0, float('nan')):
            for _ in range(3):
                scan = make_scan(self.stamp(), self.robot_x)
                scan.angle_increment = increment
                self.publish(scan, expect_answer=False)
        self.assertEqual(self.outputs.log_count(Log.WARN, 'angle_increment is 0'), 1)
        self.assertEqual(self.outputs.log_count(Log.WARN, 'not finite'), 1)
        # One warning per reason, not one per scan.
        self.assertEqual(self.outputs.log_count(Log.WARN, 'skipped') - skipped_before, 2)
        self.assert_no_jump(before, self.publish_good(5)[-1])
        self.assert_no_errors()

    def test_04_empty_scan(self):
        before = self.publish_good(3)[-1]
        for _ in range(3):
            scan = make_scan(self.stamp(), self.robot_x, beam_count=0)
            scan.angle_max = scan.angle_min
            self.publish(scan, expect_answer=False)
        self.assertEqual(self.outputs.log_count(Log.WARN, 'no beams'), 1)
        self.assert_no_jump(before, self.publish_good(5)[-1])
        self.assert_no_errors()

    def test_05_size_changes_mid_stream(self):
        before = self.publish_good(3)[-1]
        warnings_before = self.outputs.log_count(Log.WARN, 'scan size changed')
        coarse = [self.publish(make_scan(self.stamp(), self.robot_x, beam_count=541,
                                         angle_increment=math.radians(0.5))) for _ in range(5)]
        for odometry in coarse:
            self.assert_no_jump(before, odometry)
        self.assert_no_jump(before, self.publish_good(5)[-1])
        # Once to 541 beams, once back to 1081: a warning per change, not per scan.
        self.assertEqual(self.outputs.log_count(Log.WARN, 'scan size changed') - warnings_before, 2)
        self.assert_no_errors()

    def test_06_frame_id_with_a_leading_slash(self):
        before = self.publish_good(3)[-1]
        slashed = [self.publish(make_scan(self.stamp(), self.robot_x, frame_id='/laser')) for _ in range(5)]
        for odometry in slashed:
            self.assert_output_frames(odometry)
            self.assert_no_jump(before, odometry)
        self.publish_good(2)
        self.assertEqual(self.outputs.log_count(Log.WARN, 'scan frame changed'), 0,
                         "'/laser' is the frame 'laser'")
        self.assert_no_errors()

    def test_07_time_goes_backwards(self):
        self.publish_good(2)
        driven = self.publish_good(25, step=0.02)
        self.assertAlmostEqual(driven[-1].pose.pose.position.x - driven[0].pose.pose.position.x, 0.48, delta=0.05)
        # The bag loops: the stamps start again 100 s earlier, the robot is where it is.
        DetectorBadInput.next_stamp = DetectorBadInput.next_stamp - rospy.Duration(100.0)
        restarted = self.publish_good(10)
        for odometry in restarted:
            position = odometry.pose.pose.position
            self.assertLess(math.hypot(position.x, position.y), 0.03, 'odometry did not restart at the origin')
        self.assertEqual(self.outputs.log_count(Log.WARN, 'time went backwards'), 1, 'one warning per event')
        again = self.publish_good(10, step=0.02)
        self.assertAlmostEqual(again[-1].pose.pose.position.x - restarted[-1].pose.pose.position.x, 0.2, delta=0.03)
        self.assert_no_errors()

    def test_08_missing_transform(self):
        before = self.publish_good(3)[-1]
        warnings_before = self.outputs.log_count(Log.WARN, 'no TF base_link -> laser_unmounted')
        unmounted = [self.publish(make_scan(self.stamp(), self.robot_x, frame_id='laser_unmounted'))
                     for _ in range(20)]
        for odometry in unmounted:
            self.assert_output_frames(odometry)
            # The scanner is assumed at base_link, which stays where it was: laser_odom is continuous.
            self.assert_no_jump(before, odometry)
            sensor = self.outputs.obstacles[odometry.header.stamp].sensor_pose.position
            self.assertAlmostEqual(sensor.x, odometry.pose.pose.position.x, delta=1e-6)
        self.assertEqual(self.outputs.log_count(Log.WARN, 'no TF base_link -> laser_unmounted') - warnings_before, 1,
                         'the missing transform is warned about, throttled')
        self.assertEqual(self.outputs.log_count(Log.WARN, "scan frame changed to 'laser_unmounted'"), 1)
        # Back on the mounted frame: continuous again, the sensor 0.2 m ahead of base_link.
        back = self.publish_good(5)
        self.assert_no_jump(before, back[-1])
        sensor = self.outputs.obstacles[back[-1].header.stamp].sensor_pose.position
        self.assertAlmostEqual(sensor.x - back[-1].pose.pose.position.x, MOUNTING_X, delta=0.01)
        self.assert_no_errors()

    def test_09_burst_faster_than_the_pipeline(self):
        self.publish_good(3)
        first = len(self.outputs.obstacle_order)
        burst = [make_scan(self.stamp(), self.robot_x) for _ in range(200)]
        for scan in burst:
            self.publisher.publish(scan)
        last_stamp = burst[-1].header.stamp
        deadline = rospy.get_time() + 10.0
        while last_stamp not in self.outputs.obstacles and rospy.get_time() < deadline:
            rospy.sleep(0.01)
        self.assertTrue(last_stamp in self.outputs.obstacles, 'the last scan of the burst was not answered')
        answered = self.outputs.obstacle_order[first:]
        self.assertGreater(len(answered), 0)
        self.assertEqual(answered, sorted(answered), 'outputs out of order')
        after = self.publish_good(5)
        self.assert_no_jump(after[0], after[-1])
        self.assert_no_errors()

    def test_10_mounting_arrives_late(self):
        before = self.publish_good(3)[-1]
        for _ in range(5):
            self.assert_no_jump(before, self.publish(make_scan(self.stamp(), self.robot_x, frame_id='laser_late')))
        broadcaster = tf2_ros.StaticTransformBroadcaster()
        broadcaster.sendTransform(planar_transform(rospy.Time.now(), 'base_link', 'laser_late', MOUNTING_X, 0.0, 0.0))
        deadline = rospy.get_time() + 5.0
        while self.outputs.log_count(Log.INFO, 'found TF base_link -> laser_late') == 0 and rospy.get_time() < deadline:
            self.assert_no_jump(before, self.publish(make_scan(self.stamp(), self.robot_x, frame_id='laser_late')))
        self.assertEqual(self.outputs.log_count(Log.INFO, 'found TF base_link -> laser_late'), 1)
        mounted = [self.publish(make_scan(self.stamp(), self.robot_x, frame_id='laser_late')) for _ in range(5)]
        for odometry in mounted:
            self.assert_no_jump(before, odometry)
            sensor = self.outputs.obstacles[odometry.header.stamp].sensor_pose.position
            self.assertAlmostEqual(sensor.x - odometry.pose.pose.position.x, MOUNTING_X, delta=0.01)
        self.assert_no_errors()


if __name__ == '__main__':
    run_test_node('detector_bad_input', DetectorBadInput)
