#!/usr/bin/env python3
"""rostest node: RViz started by rviz.launch (under Xvfb) loads the detector's configuration
(rviz/detector.rviz) and subscribes to every topic of its displays: the scan, the static scan, the
markers, the laser odometry, the moving people and TF. A configuration that fails to load, or a
display on a renamed topic, leaves a topic without it."""
import os
import sys
import time
import unittest

import rosgraph
import rospy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import run_test_node  # noqa: E402

RVIZ_NODE = '/rviz'
DISPLAYED_TOPICS = {'/scan', '/scan_static', '/markers', '/laser_odom', '/moving_people', '/tf'}
START_TIME = 60.0  # s, RViz's start under Xvfb with software rendering on a loaded machine


def rviz_subscriptions(master):
    """The topics RVIZ_NODE subscribes to, from the master."""
    _, subscribers, _ = master.getSystemState()
    return {topic for topic, nodes in subscribers if RVIZ_NODE in nodes}


class RvizLaunch(unittest.TestCase):

    def test_rviz_shows_every_topic_of_its_configuration(self):
        master = rosgraph.Master(rospy.get_name())
        deadline = time.monotonic() + START_TIME
        subscribed = set()
        while time.monotonic() < deadline and not DISPLAYED_TOPICS <= subscribed:
            time.sleep(0.5)
            subscribed = rviz_subscriptions(master)
        self.assertEqual(DISPLAYED_TOPICS - subscribed, set(),
                         'RViz does not subscribe to these (it subscribes to %s)' % sorted(subscribed))


if __name__ == '__main__':
    run_test_node('rviz_launch_run', RvizLaunch)
