#!/usr/bin/env python3
"""rostest node: a launch file the README shows, run as written (replay.launch of a recording,
simulation.launch of a world), answers as a user expects: `moving_obstacles` and `laser_odom` for
the scans, with the scans' stamps, the laser odometry in TF, no error logged, and, where
~expect_moving, a MOVING obstacle. ~bag (optional): the recording replay.launch plays; the test
skips when it is missing (../shared/data/real/ is needed)."""
import os
import sys
import time
import unittest

import rosbag
import rospy
import tf2_ros

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import DetectorOutputs, run_test_node  # noqa: E402

MIN_ANSWERED = 0.8  # share of the scans played so far that got a moving_obstacles message


class LaunchFileRun(unittest.TestCase):

    def setUp(self):
        self.bag = rospy.get_param('~bag', '')
        if self.bag and not os.path.exists(self.bag):
            self.skipTest('recording not found: %s (../shared/data/real/ is needed)' % self.bag)
        self.seconds = rospy.get_param('~seconds', 10.0)
        self.expect_moving = rospy.get_param('~expect_moving', False)
        self.outputs = DetectorOutputs(rospy.get_param('~detector_name', 'moving_obstacle_detector'))
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)

    def run_for_a_while(self):
        """Wall seconds of the run; returns the MOVING reports seen."""
        moving = 0
        counted = set()
        deadline = time.monotonic() + self.seconds
        while time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.1)
            for stamp, message in list(self.outputs.obstacles.items()):
                if stamp not in counted:
                    counted.add(stamp)
                    moving += sum(o.state == o.MOVING for o in message.obstacles)
        return moving

    def test_the_detector_answers_the_scans(self):
        moving = self.run_for_a_while()
        stamps = sorted(self.outputs.obstacles)
        self.assertGreater(len(stamps), 10, 'too few moving_obstacles messages in %.0f s' % self.seconds)
        self.assertTrue(self.outputs.odometry, 'no laser_odom')
        self.assertEqual(self.outputs.errors(), [])
        frame = self.outputs.obstacles[stamps[-1]].header.frame_id
        self.assertTrue(self.tf_buffer.can_transform(frame, 'base_link', rospy.Time(0), rospy.Duration(2.0)),
                        'no TF %s -> base_link' % frame)
        if self.bag:
            self.assert_stamps_are_the_recordings(stamps)
        if self.expect_moving:
            self.assertGreater(moving, 0, 'nothing MOVING in %.0f s' % self.seconds)

    def assert_stamps_are_the_recordings(self, stamps):
        with rosbag.Bag(self.bag) as bag:
            scans = [message.header.stamp for _, message, _ in bag.read_messages()
                     if getattr(message, '_type', '') == 'sensor_msgs/LaserScan']
        self.assertTrue(set(stamps) <= set(scans), 'stamps that are no scan of the recording')
        played = [stamp for stamp in scans if stamp <= stamps[-1]]
        self.assertGreaterEqual(len(stamps), MIN_ANSWERED * len(played),
                                '%d answers to %d scans played' % (len(stamps), len(played)))


if __name__ == '__main__':
    run_test_node('launch_file_run', LaunchFileRun)
