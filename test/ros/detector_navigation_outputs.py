#!/usr/bin/env python3
"""rostest node: the outputs a navigation stack reads, on a live stream with a walker.

The robot stands at the origin of the synthetic room (its scanner 0.2 m ahead of base_link); a
12 cm walker goes to and fro along y at x = 3.2 m, at up to 0.9 m/s. The test publishes the
scans at 40 Hz for 8 s and subscribes to static_points, moving_points (sensor_msgs/PointCloud2)
and moving_people (geometry_msgs/PoseArray) besides moving_obstacles. Asserts that each comes
for nearly every scan with the scan's stamp; that the two clouds together hold every beam that
saw a surface, once, at the scan's range and bearing; that the moving points lie on the walker
and are there in most scans once it is tracked; and that moving_people holds exactly the MOVING
obstacles of the same scan, on the walker. About 15 s.
"""
import math
import os
import sys
import time
import unittest

import rospy
from geometry_msgs.msg import PoseArray
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (ANGLE_INCREMENT, ANGLE_MIN, MOUNTING_X, ROOM_WALLS, DetectorOutputs,  # noqa: E402
                              ScanStream, box_walls, make_scan, run_test_node, scanner_ranges)

from laser_moving_obstacles.msg import MovingObstacle  # noqa: E402

WALKER_X = 3.2            # m, in odom (= base_link at the first scan; the robot stands)
WALKER_AMPLITUDE = 1.0    # m along y
WALKER_OMEGA = 0.9        # rad/s: at most 0.9 m/s
WALKER_HALF_SIZE = 0.06   # m
STREAM_SECONDS = 8.0
TRACKED_AFTER = 3.0       # s into the stream: the walker is MOVING from then on, in most scans
MIN_ANSWERED = 0.9
MIN_MOVING_SHARE = 0.6    # of the scans after TRACKED_AFTER with moving points on the walker
ON_WALKER = 0.15          # m from the walker's centre: a point or pose on it


class Recorder(object):
    """Messages of one topic by header stamp."""

    def __init__(self, topic, message_type):
        self.by_stamp = {}
        rospy.Subscriber(topic, message_type, self.on_message, queue_size=500)

    def on_message(self, message):
        self.by_stamp[message.header.stamp] = message


class DetectorNavigationOutputs(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.outputs = DetectorOutputs(rospy.get_param('~detector_name', '/moving_obstacle_detector'))
        cls.static_points = Recorder('static_points', PointCloud2)
        cls.moving_points = Recorder('moving_points', PointCloud2)
        cls.moving_people = Recorder('moving_people', PoseArray)
        cls.scans = {}
        cls.stream = ScanStream(cls.scan_at)
        if not cls.stream.wait_for_subscriber():
            raise AssertionError('the detector never subscribed to scan')
        time.sleep(1.0)  # our subscriptions connect: the detector publishes only while subscribed
        cls.start = rospy.Time.now()
        cls.stream.start()
        time.sleep(STREAM_SECONDS)
        cls.stream.stop()
        time.sleep(1.0)

    @classmethod
    def walker_y(cls, stamp):
        return WALKER_AMPLITUDE * math.sin(WALKER_OMEGA * (stamp - cls.start).to_sec())

    @classmethod
    def scan_at(cls, stamp, _index):
        walls = ROOM_WALLS + box_walls(WALKER_X, cls.walker_y(stamp), WALKER_HALF_SIZE)
        scan = make_scan(stamp, ranges=list(scanner_ranges(0.0, walls=walls)))
        cls.scans[stamp] = scan
        return scan

    def stamps(self):
        return self.stream.stamps()

    def tracked_stamps(self):
        return [stamp for stamp in self.stamps() if (stamp - self.start).to_sec() >= TRACKED_AFTER]

    def test_each_output_for_nearly_every_scan(self):
        for name, recorder in (('static_points', self.static_points), ('moving_points', self.moving_points),
                               ('moving_people', self.moving_people)):
            answered = [stamp for stamp in self.stamps() if stamp in recorder.by_stamp]
            self.assertGreaterEqual(len(answered), MIN_ANSWERED * len(self.stamps()),
                                    '%s: %d of %d scans' % (name, len(answered), len(self.stamps())))

    def test_the_clouds_hold_every_beam_that_saw_a_surface_once(self):
        checked = 0
        for stamp in self.stamps():
            if stamp not in self.static_points.by_stamp or stamp not in self.moving_points.by_stamp:
                continue
            ranges = self.scans[stamp].ranges
            seen = {}  # beam -> range, read back from the bearing and distance of each point
            for cloud in (self.static_points.by_stamp[stamp], self.moving_points.by_stamp[stamp]):
                self.assertEqual(cloud.header.frame_id, 'laser')
                for x, y in point_cloud2.read_points(cloud, ('x', 'y')):
                    beam = int(round((math.atan2(y, x) - ANGLE_MIN) / ANGLE_INCREMENT))
                    self.assertNotIn(beam, seen, 'beam %d twice at %.3f' % (beam, stamp.to_sec()))
                    seen[beam] = math.hypot(x, y)
            surface = [beam for beam, r in enumerate(ranges) if math.isfinite(r)]
            self.assertEqual(sorted(seen), surface, 'scan at %.3f' % stamp.to_sec())
            worst = max(abs(seen[beam] - ranges[beam]) for beam in surface)
            self.assertLess(worst, 1e-3, 'scan at %.3f' % stamp.to_sec())
            checked += 1
        self.assertGreater(checked, 0)

    def test_moving_points_on_the_walker_in_most_scans(self):
        with_points = 0
        tracked = self.tracked_stamps()
        for stamp in tracked:
            cloud = self.moving_points.by_stamp.get(stamp)
            if cloud is None:
                continue
            points = list(point_cloud2.read_points(cloud, ('x', 'y')))
            walker = (WALKER_X - MOUNTING_X, self.walker_y(stamp))  # in the scanner's frame
            off = [p for p in points if math.hypot(p[0] - walker[0], p[1] - walker[1]) > ON_WALKER]
            self.assertEqual(off, [], 'moving points off the walker at %.3f' % stamp.to_sec())
            with_points += bool(points)
        print('moving points in %d of %d scans after %.0f s' % (with_points, len(tracked), TRACKED_AFTER))
        self.assertGreaterEqual(with_points, MIN_MOVING_SHARE * len(tracked))

    def test_moving_people_are_the_moving_obstacles(self):
        compared = 0
        for stamp, poses in list(self.moving_people.by_stamp.items()):
            obstacles = self.outputs.obstacles.get(stamp)
            if obstacles is None:
                continue
            self.assertEqual(poses.header.frame_id, obstacles.header.frame_id)
            moving = [o.position for o in obstacles.obstacles if o.state == MovingObstacle.MOVING]
            self.assertEqual([(p.position.x, p.position.y) for p in poses.poses], [(m.x, m.y) for m in moving])
            for pose in poses.poses:
                self.assertLess(math.hypot(pose.position.x - WALKER_X, pose.position.y - self.walker_y(stamp)),
                                2.0 * ON_WALKER, 'a moving person off the walker at %.3f' % stamp.to_sec())
            compared += 1
        self.assertGreater(compared, 0)
        self.assertGreater(sum(1 for p in self.moving_people.by_stamp.values() if p.poses), 0)


if __name__ == '__main__':
    run_test_node('detector_navigation_outputs', DetectorNavigationOutputs)
