#!/usr/bin/env python3
"""rostest node for recording_replay.test: bag -> bag_to_recording -> sick_emulator
--recording -> pseudo-terminal -> driver nodelets -> /nav200/pose and /scan, compared
with what went into the bag (to the telegrams' resolution: 1 mm, 2 pi / 65536 rad)."""
import math
import os
import shutil
import subprocess
import tempfile
import threading
import unittest

import rosbag
import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from sensor_msgs.msg import LaserScan

POSE_SIGMA_M = 0.005  # the NAV200 driver's default pose_sigma_m


def recorded_pose(k):
    """Pose k of the recorded run: a circle of 1 m about (3, 2), 8 Hz, quality 80."""
    a = 0.2 * k
    return 3.0 + math.cos(a), 2.0 + math.sin(a), math.atan2(math.sin(a + math.pi / 2), math.cos(a + math.pi / 2))


def recorded_ranges(k):
    """Scan k: a range pattern that changes from scan to scan, every 7th beam no echo."""
    return [float('inf') if i % 7 == 3 else 1.0 + 0.01 * (k % 50) + 0.002 * i for i in range(181)]


class RecordingReplayCheck(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.poses, self.scans = [], []
        rospy.Subscriber('/nav200/pose', PoseWithCovarianceStamped, self.on_pose)
        rospy.Subscriber('/scan', LaserScan, self.on_scan)
        self.dir = tempfile.mkdtemp(prefix='replay_')
        self.addCleanup(shutil.rmtree, self.dir, True)
        self.emulators = []

    def tearDown(self):
        for p in self.emulators:
            p.terminate()
            p.wait(timeout=10)

    def on_pose(self, msg):
        with self.lock:
            self.poses.append(msg)

    def on_scan(self, msg):
        with self.lock:
            self.scans.append(msg)

    def write_bag(self, path):
        with rosbag.Bag(path, 'w') as bag:
            t0 = rospy.Time(1000.0)
            for k in range(160):  # 20 s of NAV200 poses
                m = PoseWithCovarianceStamped()
                m.header.stamp = t0 + rospy.Duration(k / 8.0)
                m.header.frame_id = 'map'
                x, y, yaw = recorded_pose(k)
                m.pose.pose.position.x, m.pose.pose.position.y = x, y
                m.pose.pose.orientation.z, m.pose.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
                sxy = POSE_SIGMA_M * 100.0 / 80
                m.pose.covariance[0] = m.pose.covariance[7] = sxy * sxy
                bag.write('/nav200/pose', m, m.header.stamp)
            for k in range(200):  # 20 s of scans at 10 Hz
                s = LaserScan()
                s.header.stamp = t0 + rospy.Duration(k / 10.0)
                s.header.frame_id = 'laser_link'
                s.angle_min, s.angle_increment = -math.pi / 2, math.pi / 180
                s.range_min, s.range_max = 0.1, 8.0
                s.ranges = recorded_ranges(k)
                bag.write('/scan', s, s.header.stamp)

    def convert(self, bag, device):
        out = os.path.join(self.dir, device + '.csv')
        r = subprocess.run(['rosrun', 'nav_drivers', 'bag_to_recording', bag, out, '--device', device,
                            '--reflectors', '6'], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        return out

    def emulate(self, device, recording, link):
        self.emulators.append(subprocess.Popen(
            ['rosrun', 'nav_hil', 'sick_emulator', '--device', device, '--link', link,
             '--recording', recording]))

    def test_the_drivers_publish_what_was_recorded(self):
        bag = os.path.join(self.dir, 'run.bag')
        self.write_bag(bag)
        self.emulate('nav200', self.convert(bag, 'nav200'), rospy.get_param('~nav200_link'))
        self.emulate('lms291', self.convert(bag, 'lms291'), rospy.get_param('~lms291_link'))
        deadline = rospy.Time.now() + rospy.Duration(40.0)
        while rospy.Time.now() < deadline and not rospy.is_shutdown():
            with self.lock:
                if len(self.poses) >= 40 and len(self.scans) >= 40:
                    break
            rospy.sleep(0.2)
        with self.lock:
            poses, scans = list(self.poses), list(self.scans)
        self.assertGreaterEqual(len(poses), 40)
        self.assertGreaterEqual(len(scans), 40)
        # Every pose is one of the recorded ones, in the recorded order.
        recorded = [recorded_pose(k) for k in range(160)]
        last = -1
        matched = set()
        for m in poses:
            x, y = m.pose.pose.position.x, m.pose.pose.position.y
            q = m.pose.pose.orientation
            yaw = math.atan2(2 * q.w * q.z, 1 - 2 * q.z * q.z)
            k = min(range(160), key=lambda i: math.hypot(recorded[i][0] - x, recorded[i][1] - y))
            self.assertLess(math.hypot(recorded[k][0] - x, recorded[k][1] - y), 0.0011, (k, x, y))
            dyaw = math.atan2(math.sin(yaw - recorded[k][2]), math.cos(yaw - recorded[k][2]))
            self.assertLess(abs(dyaw), 2e-4, (k, yaw))
            self.assertGreaterEqual(k, last)
            last = k
            matched.add(k)
            # The quality came back through the covariance: 80 -> sigma * 100 / 80.
            self.assertAlmostEqual(math.sqrt(m.pose.covariance[0]), POSE_SIGMA_M * 100 / 80, places=6)
        self.assertGreaterEqual(len(matched), 20)
        # Every scan is one of the recorded ones, beam for beam.
        seen = set()
        for s in scans:
            k = int(round((s.ranges[0] - 1.0) / 0.01))
            want = recorded_ranges(k)
            for i, (got, w) in enumerate(zip(s.ranges, want)):
                if math.isinf(w):
                    self.assertFalse(math.isfinite(got) and got <= s.range_max, (k, i, got))
                else:
                    self.assertAlmostEqual(got, w, delta=0.0011, msg=(k, i))
            seen.add(k)
        self.assertGreaterEqual(len(seen), 10)


if __name__ == '__main__':
    rospy.init_node('recording_replay_check')
    rostest.rosrun('nav_hil', 'recording_replay_check', RecordingReplayCheck)
