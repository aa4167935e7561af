#!/usr/bin/env python3
"""rostest node: under ten times its scanner's rate the detector keeps the newest scans, its
latency stays bounded and its memory flat.

Publishes scans of a cluttered room (the robot driving to and fro along x; ten posts, three
walkers and a box crossing in front of it) at 400 Hz, ten times a UTM-30LX's 40 Hz, each stamped
when it is published, as a driver does; the Python publisher reaches 370-390 Hz here. Sharing the
two cores with the publisher, the detector processes fewer than half of them: its subscription
keeps the newest five and drops the rest. Asserts:
- it keeps the newest: when each answer arrives, few scans have been published after the one it
  answers, and no more at the end of the load than at its start (a stage that queues every scan
  and falls behind makes that number grow by the scans it cannot process: with one in front of
  the detector its median was 780 in the first 10 s and 6 100 in the last);
- its latency (publication of a scan to the arrival of its laser_odom) stays bounded, at the end
  of the load as at its start. The bounds are generous (a shared 2-core machine, a Python
  publisher and subscriber) because they catch a growing backlog, not a slow detector;
- the resident memory of its process (the nodelet manager's, read from /proc) is flat once the
  TF buffer has filled;
- every scan published is counted in the diagnostics: processed, skipped or dropped before the
  detector, and the diagnostics warned of the scans lost;
- no output is NaN or infinite, and it logged no error.

Duration: 45 s of load (LOAD_DURATION), not a minute: 17 000 scans, of which the detector
processes about 7 500. The detector's TF buffer (10 s of its own odom -> base_link, at the rate
it processes) fills in the first 10 s (WARM_UP); the memory is compared over the 35 s after it,
the lag and latency between the first and the last 10 s. A backlog shows within seconds at this
rate, and a leak of 1 kB per processed scan adds 6 MB in those 35 s; a minute would add CI time
and no finding, and memory_soak (scripts/benchmark --soak) covers 10^6 scans for smaller leaks.
About 60 s in all.
"""
import array
import bisect
import math
import os
import statistics
import sys
import time
import unittest

import rospy
from diagnostic_msgs.msg import DiagnosticStatus

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import (ROOM_WALLS, SCAN_PERIOD, DetectorDiagnostics, DetectorOutputs,  # noqa: E402
                              LiveOutputChecks, ScanStream, box_walls, make_scan, node_pid, resident_kb,
                              run_test_node, scanner_ranges, wait_for_detector)

LOAD_RATE = 10.0 / SCAN_PERIOD   # Hz, ten times the scanner's rate
LOAD_DURATION = 45.0             # s of load (see the docstring for why not a minute)
WARM_UP = 10.0                   # s: the detector's TF buffer holds 10 s of its own transforms
WINDOW = 10.0                    # s at the start and at the end of the load that are compared
CYCLE_SCANS = 1600               # scans of one cycle of the scene (4 s at 400 Hz), computed once
KEEP_OBSTACLES_EVERY = 20        # moving_obstacles messages kept to check, of all that arrive
# Scans published after the answered one when its answer arrives: the subscription queue (5), the
# scan in the callback, the publisher's and the test's own delays; the median is 0-15 here, the
# worst 20-40. The worst may be 1 s of load, and the median at the end of the load may exceed the
# one at its start by a tenth of a second of scans. A stage that falls behind exceeds both within
# seconds.
MAX_SCANS_BEHIND = 400
MAX_SCANS_BEHIND_GROWTH = 40
# Latency: the median here is 1-40 ms, the worst 0.3-0.6 s (the machine busy with other work). A
# backlog grows by ~0.3 s per second of load at this rate: it passes the 2 s within seconds, and
# the median of the last window exceeds that of the first by seconds.
MAX_LATENCY = 2.0                # s, the worst answer
MAX_LATENCY_GROWTH = 0.1         # s, median of the last window over that of the first
# Memory: after the warm-up the RSS grows here by 0.1-0.9 MB, in steps of up to 2 MB (the allocator
# taking a new block); 4 MB is 500 bytes per scan processed after it, where a leaked scan is 4.3 kB.
MAX_MEMORY_GROWTH_KB = 4096
MIN_LOAD_RATE = 0.5 * LOAD_RATE  # below that the test did not load the detector as it means to


def scene_walls(phase):
    """The walls of the room at `phase` (rad) of the cycle: ten 8 cm posts, three 12 cm walkers
    crossing at y = 1.2 sin(phase + k) (up to 1.9 m/s), a 0.3 m box at y = sin(phase)."""
    walls = ROOM_WALLS + box_walls(3.0, math.sin(phase), 0.15)
    for post_x in (1.0, 1.8, 2.6, 3.4, 4.2):
        for post_y in (-1.5, 2.2):
            walls += box_walls(post_x, post_y, 0.04)
    for k, walker_x in enumerate((1.4, 2.2, 3.8)):
        walls += box_walls(walker_x, 1.2 * math.sin(phase + k), 0.06)
    return walls


def scene_scans():
    """Ranges of one cycle of the scene, the robot at x = 0.3 sin(phase), at 400 Hz (4 s)."""
    phases = (2.0 * math.pi * index / CYCLE_SCANS for index in range(CYCLE_SCANS))
    return [array.array('f', scanner_ranges(0.3 * math.sin(phase), walls=scene_walls(phase)))
            for phase in phases]


def start_end_and_worst(values_by_time):
    """The median of the values in the first WINDOW s of the load, that in the last, and the largest
    value, of (seconds into the load, value) pairs."""
    first = statistics.median(value for moment, value in values_by_time if moment < WINDOW)
    last = statistics.median(value for moment, value in values_by_time if moment >= LOAD_DURATION - WINDOW)
    return first, last, max(value for _, value in values_by_time)


class DetectorLoad(unittest.TestCase, LiveOutputChecks):

    @classmethod
    def setUpClass(cls):
        detector_name = rospy.get_param('~detector_name', '/moving_obstacle_detector')
        cls.outputs = DetectorOutputs(detector_name, keep_obstacles_every=KEEP_OBSTACLES_EVERY)
        cls.diagnostics = DetectorDiagnostics(detector_name)
        cls.pid = node_pid(rospy.get_param('~process_node', '/laser_nodelet_manager'))
        cycle = scene_scans()
        cls.stream = ScanStream(lambda stamp, index: make_scan(stamp, ranges=list(cycle[index % CYCLE_SCANS])))
        wait_for_detector(cls.stream)
        cls.memory = cls.load_and_sample_memory()
        cls.load_scans = len(cls.stream.published)
        cls.update_diagnostics()

    @classmethod
    def load_and_sample_memory(cls):
        """Runs the load for LOAD_DURATION s; returns (seconds into the load, RSS in kB) once a second."""
        samples = []
        start = time.monotonic()
        cls.stream.start(LOAD_RATE)
        while time.monotonic() - start < LOAD_DURATION:
            samples.append((time.monotonic() - start, resident_kb(cls.pid)))
            time.sleep(1.0)
        cls.stream.stop()
        cls.load_start = start
        return samples

    @classmethod
    def update_diagnostics(cls):
        """Scans at the sensor's rate for 2.5 s after the load: the diagnostics, published at most once
        a second and only on a scan, then count every scan of the load."""
        time.sleep(0.5)
        cls.stream.start()
        time.sleep(2.5)
        cls.stream.stop()
        time.sleep(0.5)

    def answers(self):
        """(seconds into the load at arrival, scans published after the answered one by then, latency in s)
        of each laser_odom answering a scan of the load."""
        published = self.stream.published[:self.load_scans]
        index_of = {stamp: index for index, (stamp, _) in enumerate(published)}
        publish_times = [moment for _, moment in published]
        rows = []
        for stamp, arrival in list(self.outputs.arrival.items()):
            index = index_of.get(stamp)
            if index is None:
                continue
            behind = bisect.bisect_right(publish_times, arrival) - 1 - index
            rows.append((arrival - self.load_start, behind, arrival - publish_times[index]))
        return sorted(rows)

    def test_load_was_applied(self):
        rate = self.load_scans / LOAD_DURATION
        print('published %d scans in %.0f s (%.0f Hz), %d answered'
              % (self.load_scans, LOAD_DURATION, rate, len(self.answers())))
        self.assertGreater(rate, MIN_LOAD_RATE, 'the test published too slowly to load the detector')
        self.assertGreater(len(self.answers()), 0.1 * self.load_scans)

    def test_keeps_the_newest(self):
        first, last, worst = start_end_and_worst([(moment, scans) for moment, scans, _ in self.answers()])
        print('scans behind: median %.0f in the first %.0f s, %.0f in the last, worst %d'
              % (first, WINDOW, last, worst))
        self.assertLessEqual(worst, MAX_SCANS_BEHIND)
        self.assertLessEqual(last - first, MAX_SCANS_BEHIND_GROWTH, 'the detector fell behind')
        # The last scan of the load reaches the detector after it has drained its queue.
        self.assertIn(self.stream.published[self.load_scans - 1][0], self.outputs.odometry)

    def test_latency_stays_bounded(self):
        first, last, worst = start_end_and_worst([(moment, seconds) for moment, _, seconds in self.answers()])
        print('latency: median %.1f ms in the first %.0f s, %.1f ms in the last, worst %.1f ms'
              % (1e3 * first, WINDOW, 1e3 * last, 1e3 * worst))
        self.assertLessEqual(worst, MAX_LATENCY)
        self.assertLessEqual(last - first, MAX_LATENCY_GROWTH, 'the latency grew over the load')

    def test_memory_stays_flat(self):
        after_warm_up = [kb for moment, kb in self.memory if moment >= WARM_UP]
        print('RSS (kB, once a second): %s' % ' '.join(str(kb) for _, kb in self.memory))
        growth = after_warm_up[-1] - min(after_warm_up)
        self.assertLessEqual(growth, MAX_MEMORY_GROWTH_KB, 'RSS grew by %d kB over %.0f s of load after the warm-up'
                             % (growth, LOAD_DURATION - WARM_UP))

    def test_every_scan_is_counted(self):
        self.assertGreater(self.diagnostics.updates, 0, 'no diagnostics from the detector')
        keys = ('scans processed', 'scans skipped', 'scans dropped before the detector')
        for key in keys:
            self.assertIn(key, self.diagnostics.values, 'the diagnostics do not count the %s' % key)
        counted = sum(self.diagnostics.count(key) for key in keys)
        print('diagnostics: %s' % self.diagnostics.values)
        # The newest diagnostics came after the load, during the slower scans that followed it.
        self.assertGreaterEqual(counted, self.load_scans)
        self.assertLessEqual(counted, len(self.stream.published))

    def test_lost_scans_are_a_warning(self):
        warnings = [message for _, level, message in self.diagnostics.statuses if level == DiagnosticStatus.WARN]
        self.assertTrue(any('lost before the detector' in message for message in warnings),
                        'the diagnostics never warned of the scans lost under load: %s' % sorted(set(warnings)))

    def test_outputs_finite_and_no_errors(self):
        kept_expected = len(self.outputs.obstacle_order) // KEEP_OBSTACLES_EVERY
        self.assertGreaterEqual(len(self.outputs.obstacles), kept_expected)
        self.assert_outputs_finite(self.outputs)
        self.assertEqual(self.outputs.errors(), [])


if __name__ == '__main__':
    run_test_node('detector_load', DetectorLoad)
