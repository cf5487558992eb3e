#!/usr/bin/env python3
"""rostest node for nav200_driver.test, nav350_driver.test and lms291_driver.test: the
driver nodelet reads a sick_emulator on a pseudo-terminal that injects corrupted bytes,
truncated telegrams, bad checksums and noise bursts, and whose port vanishes for a while
in the middle of the run. Checks that data flow before and after the port vanished, that
what arrives is sane, and that the driver counted the faults in its diagnostics.
~device: nav200, nav350 or lms291."""
import math
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_stack_msgs.msg import ReflectorScan
from sensor_msgs.msg import LaserScan


class SerialDriverCheck(unittest.TestCase):
    def setUp(self):
        self.device = rospy.get_param('~device')
        self.vanish_at = rospy.get_param('~vanish_at')  # s after the test starts
        self.vanish_for = rospy.get_param('~vanish_for')
        self.duration = rospy.get_param('~duration')
        self.msgs = []
        self.diag = {}
        if self.device == 'nav200':
            rospy.Subscriber('/nav200/pose', PoseWithCovarianceStamped, self.on_msg)
        elif self.device == 'nav350':
            rospy.Subscriber('/nav200/reflectors', ReflectorScan, self.on_msg)
        else:
            rospy.Subscriber('/scan', LaserScan, self.on_msg)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diag)

    def on_msg(self, msg):
        self.msgs.append((rospy.get_time(), msg))

    def on_diag(self, msg):
        for s in msg.status:
            if self.device.upper() in s.name:
                self.diag = {kv.key: kv.value for kv in s.values}

    def test_data_flow_through_faults_and_a_vanished_port(self):
        start = rospy.get_time()
        rospy.sleep(self.duration)
        rel = [(t - start, m) for t, m in self.msgs]
        before = [m for t, m in rel if 1.0 < t < self.vanish_at]
        after = [m for t, m in rel if t > self.vanish_at + self.vanish_for + 3.0]
        print('%s: %d messages, %d before the port vanished, %d after; diagnostics %s'
              % (self.device, len(rel), len(before), len(after), self.diag))
        self.assertGreater(len(before), 5)
        self.assertGreater(len(after), 5)  # reconnected
        bad = int(self.diag.get({'nav200': 'NAV200_BAD_BCC', 'nav350': 'NAV350_DROPPED_TELEGRAMS',
                                 'lms291': 'LMS291_BAD_CRC'}[self.device], 0))
        skipped = int(self.diag.get('%s_SKIPPED_BYTES' % self.device.upper(), 0))
        self.assertGreater(bad + skipped, 0, self.diag)  # the faults were seen, and survived
        if self.device == 'nav200':
            self.check_poses([m for _, m in rel])
        elif self.device == 'nav350':
            self.check_reflectors([m for _, m in rel])
        else:
            self.check_scans([m for _, m in rel])

    def check_poses(self, poses):
        # The emulated robot circles at 0.15 m/s, 0.25 rad/s: speed and turn rate from the
        # decoded poses (x, y in mm, heading 32768 = pi) must say so.
        pts = [(m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y,
                2 * math.atan2(m.pose.pose.orientation.z, m.pose.pose.orientation.w)) for m in poses]
        for p in poses:
            self.assertEqual(p.header.frame_id, 'map')
            self.assertGreater(p.pose.covariance[0], 0.0)
        pairs = [(a, b) for a, b in zip(pts, pts[1:]) if 0.05 < b[0] - a[0] < 0.5]
        self.assertGreater(len(pairs), 10)
        speeds = sorted(math.hypot(b[1] - a[1], b[2] - a[2]) / (b[0] - a[0]) for a, b in pairs)
        turns = sorted(math.atan2(math.sin(b[3] - a[3]), math.cos(b[3] - a[3])) / (b[0] - a[0])
                       for a, b in pairs)
        median_speed, median_turn = speeds[len(speeds) // 2], turns[len(turns) // 2]
        print('median speed %.3f m/s, turn rate %.3f rad/s' % (median_speed, median_turn))
        self.assertAlmostEqual(median_speed, 0.15, delta=0.05)
        self.assertAlmostEqual(median_turn, 0.25, delta=0.08)

    def check_reflectors(self, scans):
        # Fig. 9's room: 5 x 5.5 m, eight reflectors with ids 1 .. 8 on its walls. Every
        # revolution sees several, within the room's diagonal.
        stamps = []
        for s in scans:
            self.assertEqual(s.header.frame_id, 'nav200_link')
            self.assertAlmostEqual(s.scan_time, 0.125, places=5)
            self.assertEqual(len(s.range), len(s.bearing))
            self.assertEqual(len(s.range), len(s.id))
            self.assertGreaterEqual(len(s.range), 3)
            self.assertTrue(all(0.0 < r < 7.5 for r in s.range), s.range)
            self.assertTrue(all(0.0 <= b < 2 * math.pi for b in s.bearing), s.bearing)
            self.assertTrue(set(s.id) <= set(range(1, 9)), s.id)
            # Each once, but for one seen at the start and again at the end of a revolution
            # (the robot turns while the head does).
            self.assertLessEqual(len(s.id), len(set(s.id)) + 1, s.id)
            stamps.append(s.header.stamp.to_sec())
        # One scan per revolution (8 Hz): the stamps step by about 0.125 s.
        steps = sorted(b - a for a, b in zip(stamps, stamps[1:]) if b > a)
        self.assertAlmostEqual(steps[len(steps) // 2], 0.125, delta=0.04)

    def check_scans(self, scans):
        for s in scans:
            self.assertEqual(s.header.frame_id, 'laser_link')
            self.assertEqual(len(s.ranges), 181)
            self.assertAlmostEqual(s.angle_min, -math.pi / 2, places=5)
            self.assertAlmostEqual(s.angle_max, math.pi / 2, places=5)
            finite = [r for r in s.ranges if math.isfinite(r)]
            self.assertGreater(len(finite), 90)  # the room's walls are within 8 m
            self.assertTrue(all(0.0 < r <= s.range_max for r in finite))
            self.assertTrue(all(r > 0 for r in s.ranges if not math.isfinite(r)))  # +inf only


if __name__ == '__main__':
    rospy.init_node('serial_driver_check')
    rostest.rosrun('nav_hil', 'serial_driver_check', SerialDriverCheck)
