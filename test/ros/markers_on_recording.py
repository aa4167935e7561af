#!/usr/bin/env python3
"""rostest node: plays a real recording's scans and checks the detector's `markers`.

Publishes every LaserScan of the bag given in ~bag on `scan`, one at a time, and waits for the
markers of each. Asserts that markers arrive for (nearly) every scan, carry the scan's stamp and
its frame without a leading slash, and show segments, polylines and significant points that lie
on the scan's measured points.
"""
import math
import os
import sys
import unittest

import rosbag
import rospy
import rostest
from sensor_msgs.msg import LaserScan
from visualization_msgs.msg import MarkerArray

SCAN_NAMESPACES = ('segments', 'polylines', 'real_significant_points', 'apparent_significant_points')
OBSTACLE_NAMESPACE = 'obstacles'  # tracked objects, in the fixed frame


class MarkersOnRecording(unittest.TestCase):

    def setUp(self):
        self.bag_path = rospy.get_param('~bag')
        self.max_scans = rospy.get_param('~max_scans', 60)
        if not os.path.exists(self.bag_path):
            self.skipTest('recording not found: %s (../shared/data/real/ is needed)' % self.bag_path)
        self.received = {}
        self.publisher = rospy.Publisher('scan', LaserScan, queue_size=10)
        rospy.Subscriber('markers', MarkerArray, self.on_markers, queue_size=50)

    def on_markers(self, message):
        stamp = message.markers[0].header.stamp if message.markers else None
        self.received[stamp] = message

    def wait_for_subscribers(self):
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while self.publisher.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
        self.assertGreater(self.publisher.get_num_connections(), 0, 'the detector never subscribed to scan')
        # The detector publishes markers only while someone listens: wait for our subscription too.
        rospy.sleep(1.0)

    def test_markers_follow_every_scan(self):
        self.wait_for_subscribers()
        scans = []
        with rosbag.Bag(self.bag_path) as bag:
            for _, scan, _ in bag.read_messages():
                if getattr(scan, '_type', '') != 'sensor_msgs/LaserScan':
                    continue
                scans.append(scan)
                if len(scans) >= self.max_scans:
                    break
        self.assertGreater(len(scans), 10)
        for scan in scans:
            self.publisher.publish(scan)
            deadline = rospy.Time.now() + rospy.Duration(2.0)
            while scan.header.stamp not in self.received and rospy.Time.now() < deadline:
                rospy.sleep(0.005)
        answered = [scan for scan in scans if scan.header.stamp in self.received]
        self.assertGreaterEqual(len(answered), len(scans) - 2,
                                'markers for only %d of %d scans' % (len(answered), len(scans)))

        expected_frame = scans[0].header.frame_id.lstrip('/')
        objects_seen = 0
        for scan in answered:
            message = self.received[scan.header.stamp]
            markers = {marker.ns: marker for marker in message.markers if marker.ns in SCAN_NAMESPACES}
            self.assertEqual(sorted(markers), sorted(SCAN_NAMESPACES))
            for marker in message.markers:
                self.assertIn(marker.ns, SCAN_NAMESPACES + (OBSTACLE_NAMESPACE,))
                # RViz 1.14 applies DELETEALL to every namespace: the scan's markers would vanish.
                self.assertNotEqual(marker.action, marker.DELETEALL, 'a DELETEALL in the markers')
                self.assertEqual(marker.header.stamp, scan.header.stamp)
                # All in the scan's frame: they show in RViz whether or not TF reaches the scanner.
                self.assertEqual(marker.header.frame_id, expected_frame)
            obstacle_outlines = [marker for marker in message.markers
                                 if marker.ns == OBSTACLE_NAMESPACE and marker.type == marker.LINE_LIST]
            self.assertEqual(len(obstacle_outlines), 1)
            self.assertGreater(len(obstacle_outlines[0].points), 0)
            points = scan_points(scan)
            segment_points = markers['segments'].points
            self.assertGreater(len(segment_points), 0)
            self.assertEqual(len(markers['segments'].colors), len(segment_points))
            for point in segment_points[::7]:
                self.assertLess(nearest_distance(points, point), 1e-3)
            polyline = markers['polylines'].points
            self.assertEqual(len(polyline) % 2, 0)
            self.assertLess(len(polyline) // 2, len(segment_points))
            significant = markers['real_significant_points'].points + markers['apparent_significant_points'].points
            objects_seen += len(significant)
            for point in significant:
                # Outline and eccentric points are measured points; corners lie within mLen of one.
                self.assertLess(nearest_distance(points, point), 0.10)
        self.assertGreater(objects_seen, 2 * len(answered))


def scan_points(scan):
    points = []
    for i, r in enumerate(scan.ranges):
        if math.isfinite(r) and scan.range_min <= r < scan.range_max:
            angle = scan.angle_min + i * scan.angle_increment
            points.append((r * math.cos(angle), r * math.sin(angle)))
    return points


def nearest_distance(points, point):
    return min(math.hypot(x - point.x, y - point.y) for x, y in points)


if __name__ == '__main__':
    rospy.init_node('markers_on_recording')
    rostest.rosrun('laser_moving_obstacles', 'markers_on_recording', MarkersOnRecording, sys.argv)
