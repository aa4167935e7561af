#!/usr/bin/env python3
"""rostest node: simulates a short run into a bag, plays it with `rosbag play --clock` through the
detector (use_sim_time), records `moving_obstacles` and `laser_odom`, and evaluates them against
the simulator's ground truth with thresholds that a broken detector misses: the walking person is
found in at least half of the scans that see it, with a precision far above reporting everything
as moving, soon after it starts, and the laser odometry stays within 0.1 m of the truth."""
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import rosbag
import rosgraph
import rospy
import rostest
from nav_msgs.msg import Odometry

from laser_moving_obstacles.evaluation.evaluate_run import EvaluationOptions, evaluate
from laser_moving_obstacles.msg import MovingObstacleArray
from laser_moving_obstacles.sim.bag_output import write_bag
from laser_moving_obstacles.sim.world_file import load_world

MIN_RECALL = 0.5              # of the moving person, per scan that sees it
MIN_PRECISION = 0.2           # everything reported MOVING would give about 1/30
MAX_LATENCY = 1.5             # s from motion onset to the first MOVING report
MAX_LASER_ODOMETRY_ATE = 0.1  # m
MIN_ANSWERED = 0.9            # share of the scans that get a moving_obstacles message
PLAYED_TOPICS = ['/scan', '/tf', '/tf_static', '/odom']


class RunRecorder:
    """Writes the detector's outputs into a bag, with the header stamps as bag times."""

    def __init__(self, path):
        self.bag = rosbag.Bag(path, 'w')
        self.lock = threading.Lock()
        self.counts = {'/moving_obstacles': 0, '/laser_odom': 0}
        self.frames = set()

    def record(self, topic):
        def callback(message):
            with self.lock:
                if self.bag is None:
                    return
                self.bag.write(topic, message, message.header.stamp)
                self.counts[topic] += 1
                self.frames.add((topic, message.header.frame_id))
        return callback

    def close(self):
        with self.lock:
            self.bag.close()
            self.bag = None


def scan_subscribed(topic='/scan'):
    """Whether some node subscribes to topic (wall-clock check, works before /clock runs)."""
    _, subscribers, _ = rosgraph.Master('/e2e_simulated_replay').getSystemState()
    return any(name == topic and nodes for name, nodes in subscribers)


class SimulatedReplay(unittest.TestCase):

    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix='e2e_simulated_replay_')
        self.simulation_bag = os.path.join(self.folder, 'simulation.bag')
        self.run_bag = os.path.join(self.folder, 'run.bag')
        world = load_world(rospy.get_param('~world'))
        self.scans, _ = write_bag(world, self.simulation_bag, rospy.get_param('~duration'), rospy.get_param('~seed'))

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def test_replay_through_nodelet(self):
        recorder = RunRecorder(self.run_bag)
        rospy.Subscriber('moving_obstacles', MovingObstacleArray, recorder.record('/moving_obstacles'), queue_size=200)
        rospy.Subscriber('laser_odom', Odometry, recorder.record('/laser_odom'), queue_size=200)
        deadline = time.time() + 15.0
        while not scan_subscribed() and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(scan_subscribed(), 'the detector never subscribed to /scan')
        player = subprocess.run(['rosbag', 'play', '--clock', '--quiet', '--delay', '1.0', self.simulation_bag,
                                 '--topics'] + PLAYED_TOPICS, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                timeout=40)
        self.assertEqual(player.returncode, 0, player.stderr.decode(errors='replace')[-1000:])
        time.sleep(1.0)   # the last outputs in flight
        recorder.close()

        answered = recorder.counts['/moving_obstacles']
        self.assertGreaterEqual(answered, MIN_ANSWERED * self.scans,
                                'moving_obstacles for only %d of %d scans' % (answered, self.scans))
        self.assertGreaterEqual(recorder.counts['/laser_odom'], MIN_ANSWERED * self.scans)
        self.assertIn(('/moving_obstacles', 'odom'), recorder.frames)

        metrics = evaluate(self.run_bag, self.simulation_bag, os.path.join(self.folder, 'evaluation'),
                           EvaluationOptions(odometry_topics=('/laser_odom',), plots=False))
        detection = metrics['detection']
        person = detection['precision_recall'][0]
        summary = ('precision %s, recall %s, latency %s s, laser odometry ATE %.3f m'
                   % (person['precision'], person['recall'], detection['latency']['mean_s'],
                      metrics['odometry']['laser_odom']['absolute']['rmse_m']))
        rospy.loginfo('e2e_simulated_replay: %s', summary)
        self.assertIsNotNone(person['recall'], summary)
        self.assertGreaterEqual(person['recall'], MIN_RECALL, summary)
        self.assertGreaterEqual(person['precision'], MIN_PRECISION, summary)
        self.assertGreaterEqual(detection['latency']['detected_onsets'], 1, summary)
        self.assertLessEqual(detection['latency']['mean_s'], MAX_LATENCY, summary)
        self.assertLess(metrics['odometry']['laser_odom']['absolute']['rmse_m'], MAX_LASER_ODOMETRY_ATE, summary)


if __name__ == '__main__':
    rospy.init_node('e2e_simulated_replay')
    rostest.rosrun('laser_moving_obstacles', 'e2e_simulated_replay', SimulatedReplay, sys.argv)
