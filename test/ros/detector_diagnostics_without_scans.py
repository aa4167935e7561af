#!/usr/bin/env python3
"""rostest node: the detector's diagnostics go on while no scan arrives.

A monitor must see a detector whose scanner is missing or has stopped: before the first scan its
status is WARN ("no scan processed yet"), and /diagnostics keep coming about once a second
whether scans arrive or not (at first, while 40 Hz scans arrive, and after they stop), the last
ones an ERROR saying that no scan came for a while. A detector that updated its diagnostics only
from the scan callback published none until the first scan and none after the last. Between, the
scans of a frame without a mounting TF are a WARN naming the missing transform, and the mounted
ones OK. About 20 s.
"""
import os
import sys
import time
import unittest

import rospy
from diagnostic_msgs.msg import DiagnosticStatus

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', 'support'))
from detector_harness import DetectorDiagnostics, ScanStream, make_scan, run_test_node  # noqa: E402

LISTEN = 4.0          # s of each phase
MAX_SILENCE = 2.0     # s between two diagnostics (the updater's period is 1 s)


class DiagnosticsWithoutScans(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.diagnostics = DetectorDiagnostics(rospy.get_param('~detector_name', '/moving_obstacle_detector'))
        cls.frame_id = 'laser'
        cls.stream = ScanStream(lambda stamp, _: make_scan(stamp, frame_id=cls.frame_id))
        if not cls.stream.wait_for_subscriber():
            raise AssertionError('the detector never subscribed to scan')
        cls.before_scans = cls.listen()
        cls.stream.start()
        cls.with_scans = cls.listen()
        cls.frame_id = 'laser_unmounted'
        cls.unmounted_scans = cls.listen()
        cls.stream.stop()
        cls.after_scans = cls.listen()

    @classmethod
    def listen(cls):
        """For LISTEN s: when it began, and the (monotonic time, level, message) of each diagnostic
        status of the detector."""
        began, first = time.monotonic(), len(cls.diagnostics.statuses)
        time.sleep(LISTEN)
        return began, cls.diagnostics.statuses[first:]

    def assert_published_throughout(self, phase, what):
        began, statuses = phase
        moments = [began] + [moment for moment, _, _ in statuses] + [began + LISTEN]
        silences = [later - earlier for earlier, later in zip(moments, moments[1:])]
        self.assertGreaterEqual(len(statuses), LISTEN / MAX_SILENCE, 'diagnostics %s: %d' % (what, len(statuses)))
        self.assertLessEqual(max(silences), MAX_SILENCE, 'no diagnostics %s for %.1f s' % (what, max(silences)))

    def test_warn_before_the_first_scan(self):
        self.assert_published_throughout(self.before_scans, 'before the first scan')
        self.assertEqual({level for _, level, _ in self.before_scans[1]}, {DiagnosticStatus.WARN})

    def test_published_while_scans_arrive_ok_when_mounted(self):
        self.assert_published_throughout(self.with_scans, 'while scans arrive')
        _, level, message = self.with_scans[1][-1]
        self.assertEqual(level, DiagnosticStatus.OK, message)

    def test_warn_without_a_mounting(self):
        self.assert_published_throughout(self.unmounted_scans, 'while unmounted scans arrive')
        _, level, message = self.unmounted_scans[1][-1]
        self.assertEqual(level, DiagnosticStatus.WARN, message)
        self.assertIn('no TF base_link -> laser_unmounted', message)

    def test_published_after_the_scans_stop_and_warn_of_it(self):
        self.assert_published_throughout(self.after_scans, 'after the scans stopped')
        _, level, message = self.after_scans[1][-1]
        self.assertEqual(level, DiagnosticStatus.ERROR, message)
        self.assertTrue(message.startswith('no scan for'), message)


if __name__ == '__main__':
    run_test_node('detector_diagnostics_without_scans', DiagnosticsWithoutScans)
