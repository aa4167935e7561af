#!/usr/bin/env python3
"""rostest node: a second detector is loaded into the detector's nodelet manager and unloaded
again, three times, while the first keeps publishing without interruption and the manager lives.

A robot drives along x at 0.15 m/s through the synthetic room; the test publishes its scans at
40 Hz on `scan`, each stamped when published. The first detector (/moving_obstacle_detector, from
the .test) answers them. A second one, /second/moving_obstacle_detector, reading the same scans
(scan:=/scan) and publishing under /second without TF, is loaded with `nodelet load` as a launch
file does and unloaded in turn: with `nodelet unload`, by interrupting its loader (which unloads
it on shutdown), and by killing its loader (the manager unloads it when their bond times out).
It processes scans for 3 s each time. Asserts that:
- the first detector answers nearly every scan of the whole run and of each load and unload,
  without an interruption, laser_odom continuous, its outputs finite;
- the second one answers while loaded, and after each unload its topics have no publisher and
  it answers no later scan;
- the manager is the same process at the end, and nothing logged an error.
About 25 s.
"""
import os
import signal
import subprocess
import sys
import time
import unittest

import rosgraph
import roslib.packages
import rospy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (DetectorOutputs, LiveOutputChecks, ScanStream, make_scan, node_pid,  # noqa: E402
                              run_test_node, wait_for, wait_for_detector)

ROBOT_SPEED = 0.15     # m/s along x
ROBOT_START_X = -1.5   # m
MANAGER = '/laser_nodelet_manager'
FIRST = '/moving_obstacle_detector'
SECOND_NAMESPACE = '/second'
SECOND = SECOND_NAMESPACE + '/moving_obstacle_detector'
LOADED_FOR = 3.0       # s the second detector processes scans each time
UNLOAD_TIMEOUT = 15.0  # s; a killed loader's bond times out after a few seconds
WAYS_TO_UNLOAD = ('nodelet unload', 'loader interrupted', 'loader killed')


def nodelet_command(*arguments):
    """The nodelet command-line tool (libnodeletlib-tools) with `arguments`."""
    return [roslib.packages.find_node('nodelet', 'nodelet')[0]] + list(arguments)


def publishers_of(topic):
    """The nodes that publish `topic`, from the master."""
    publications, _, _ = rosgraph.Master(rospy.get_name()).getSystemState()
    return next((nodes for name, nodes in publications if name == topic), [])


class DetectorSecondNodelet(unittest.TestCase, LiveOutputChecks):

    @classmethod
    def setUpClass(cls):
        cls.first = DetectorOutputs(FIRST)
        cls.second = DetectorOutputs(SECOND, namespace=SECOND_NAMESPACE)
        cls.stream = ScanStream(lambda stamp, _: make_scan(stamp, cls.true_x(stamp)))
        wait_for_detector(cls.stream)
        cls.manager_pid = node_pid(MANAGER)
        cls.start = rospy.Time.now()
        cls.cycles = []
        cls.stream.start()
        time.sleep(2.0)
        for way in WAYS_TO_UNLOAD:
            cls.cycles.append(cls.load_and_unload(way))
        time.sleep(2.0)
        cls.stream.stop()
        time.sleep(0.5)  # the answers to the last scans
        cls.end = rospy.Time.now()

    @classmethod
    def true_x(cls, stamp):
        return ROBOT_START_X + ROBOT_SPEED * (stamp - cls.start).to_sec()

    @classmethod
    def odom_x(cls, stamp):
        """Where the robot is in odom: without wheel odometry, odom's origin is its pose at the first scan."""
        return cls.true_x(stamp) - ROBOT_START_X

    @classmethod
    def load_and_unload(cls, way):
        """Loads the second detector, lets it work, unloads it `way`; returns the cycle's stamps."""
        cycle = {'way': way, 'loaded': rospy.Time.now()}
        loader = subprocess.Popen(nodelet_command('load', 'laser_moving_obstacles/DetectorNodelet', MANAGER,
                                                  '__name:=moving_obstacle_detector', '__ns:=' + SECOND_NAMESPACE,
                                                  'scan:=/scan', '_publish_tf:=false'))
        cycle['publishing'] = wait_for(lambda: len(cls.second.odometry) > cls.second_answers_before(cycle['loaded']))
        time.sleep(LOADED_FOR)
        cycle['unloading'] = rospy.Time.now()
        if way == 'nodelet unload':
            subprocess.run(nodelet_command('unload', SECOND, MANAGER), timeout=UNLOAD_TIMEOUT, check=False)
        elif way == 'loader interrupted':
            loader.send_signal(signal.SIGINT)
        else:
            loader.kill()
        cycle['unloaded'] = wait_for(lambda: not publishers_of(SECOND_NAMESPACE + '/laser_odom'), UNLOAD_TIMEOUT)
        cycle['done'] = rospy.Time.now()
        print('%s: unloaded %.1f s after it began' % (way, (cycle['done'] - cycle['unloading']).to_sec()))
        try:
            loader.wait(timeout=UNLOAD_TIMEOUT)
        except subprocess.TimeoutExpired:
            loader.kill()
            loader.wait()
        return cycle

    @classmethod
    def second_answers_before(cls, stamp):
        return sum(1 for answered in list(cls.second.odometry) if answered < stamp)

    def stamps_between(self, begin, end):
        return [stamp for stamp in self.stream.stamps() if begin <= stamp < end]

    def test_first_detector_answers_throughout(self):
        self.assert_answered(self.first, self.stream.stamps(), 'the whole run')
        for cycle in self.cycles:
            self.assert_answered(self.first, self.stamps_between(cycle['loaded'], cycle['done']),
                                 'while the second detector was loaded and unloaded (%s)' % cycle['way'])

    def test_first_detector_outputs_finite_and_continuous(self):
        self.assert_outputs_finite(self.first)
        odometry = self.first.odometry_by_stamp()
        self.assert_odometry_continuous(odometry, ROBOT_SPEED)
        self.assert_odometry_follows(odometry, self.odom_x)

    def test_second_detector_works_and_goes(self):
        for index, cycle in enumerate(self.cycles):
            self.assertTrue(cycle['publishing'], 'the second detector never answered (%s)' % cycle['way'])
            self.assertTrue(cycle['unloaded'], 'the second detector was not unloaded (%s)' % cycle['way'])
            until = self.cycles[index + 1]['loaded'] if index + 1 < len(self.cycles) else self.end
            late = [stamp for stamp in list(self.second.odometry) if cycle['done'] <= stamp < until]
            self.assertEqual(late, [], 'the unloaded second detector answered (%s)' % cycle['way'])
        self.assert_outputs_finite(self.second)

    def test_manager_survives_without_errors(self):
        self.assertEqual(node_pid(MANAGER), self.manager_pid, 'the nodelet manager is another process')
        self.assertIn(MANAGER, publishers_of('/laser_odom'))
        self.assertEqual(self.first.errors(), [])
        self.assertEqual(self.second.errors(), [])
        self.assertEqual(self.first.errors_of_node(MANAGER), [])


if __name__ == '__main__':
    run_test_node('detector_second_nodelet', DetectorSecondNodelet)
