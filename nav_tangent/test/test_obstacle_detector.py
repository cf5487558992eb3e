#!/usr/bin/env python3
"""rostest node for obstacle_detector.test. Drives base_link along x in the map frame
(tf at 50 Hz), publishes LMS291-like scans ray-cast from the laser's true pose at each
scan's stamp against one round obstacle, and checks that /obstacles reports it within
1 cm, that scans nobody can place (unknown frame) or with bad angles are dropped and
counted in the diagnostics, and that the obstacle survives them."""
import math
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TransformStamped
from nav_stack_msgs.msg import CircleObstacleArray
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

OBSTACLE = (2.5, 0.3, 0.2)  # x, y, radius in map


def base_x(t):
    return 0.2 * t  # 0.2 m/s along x from the origin


def cast(ox, oy, angle):
    cx, cy, r = OBSTACLE
    ux, uy = math.cos(angle), math.sin(angle)
    fx, fy = ox - cx, oy - cy
    b = fx * ux + fy * uy
    disc = b * b - (fx * fx + fy * fy - r * r)
    if disc < 0:
        return float('inf')
    t = -b - math.sqrt(disc)
    return t if t > 0 else float('inf')


class ObstacleDetectorCheck(unittest.TestCase):
    def setUp(self):
        self.obstacles = []
        self.diag = {}
        self.lock = threading.Lock()
        rospy.Subscriber('/obstacles', CircleObstacleArray, self.on_obstacles)
        rospy.Subscriber('/diagnostics', DiagnosticArray, self.on_diag)
        # What tf2_ros.TransformBroadcaster does (Debian ships no Python tf2_ros).
        self.tf_pub = rospy.Publisher('/tf', TFMessage, queue_size=100)
        self.static_pub = rospy.Publisher('/tf_static', TFMessage, queue_size=1, latch=True)
        mount = TransformStamped()
        mount.header.frame_id = 'base_link'
        mount.child_frame_id = 'laser_link'
        mount.transform.translation.x = 0.1
        mount.transform.translation.z = 0.4
        mount.transform.rotation.w = 1.0
        self.static_pub.publish(TFMessage(transforms=[mount]))
        self.scan_pub = rospy.Publisher('/scan', LaserScan, queue_size=50)
        self.t0 = rospy.Time.now()

    def on_obstacles(self, msg):
        with self.lock:
            self.obstacles.append(msg)

    def on_diag(self, msg):
        for status in msg.status:
            if 'obstacle detection' in status.name:
                with self.lock:
                    self.diag = {kv.key: kv.value for kv in status.values}

    def send_tf(self, stamp):
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id = 'map'
        t.child_frame_id = 'base_link'
        t.transform.translation.x = base_x((stamp - self.t0).to_sec())
        t.transform.rotation.w = 1.0
        self.tf_pub.publish(TFMessage(transforms=[t]))

    def scan(self, stamp, frame='laser_link', increment=math.pi / 180):
        s = LaserScan()
        s.header.stamp = stamp
        s.header.frame_id = frame
        s.angle_min = -math.pi / 2
        s.angle_increment = increment
        s.angle_max = math.pi / 2
        s.range_min = 0.1
        s.range_max = 8.0
        ox = base_x((stamp - self.t0).to_sec()) + 0.1
        s.ranges = [cast(ox, 0.0, -math.pi / 2 + i * math.pi / 180) for i in range(181)]
        return s

    def run_for(self, seconds, bad=False):
        rate = rospy.Rate(50)
        end = rospy.Time.now() + rospy.Duration(seconds)
        k = 0
        while rospy.Time.now() < end and not rospy.is_shutdown():
            now = rospy.Time.now()
            self.send_tf(now)
            if k % 2 == 1:  # 25 Hz scans, stamped a tick back (tf is there for them)
                stamp = now - rospy.Duration(0.02)
                self.scan_pub.publish(self.scan(stamp))
                if bad:
                    self.scan_pub.publish(self.scan(stamp, frame='nowhere_link'))
                    self.scan_pub.publish(self.scan(stamp, increment=0.0))
            k += 1
            rate.sleep()

    def latest(self):
        with self.lock:
            return self.obstacles[-1] if self.obstacles else None

    def test_detects_the_obstacle_and_survives_bad_scans(self):
        self.run_for(3.0)
        msg = self.latest()
        self.assertIsNotNone(msg)
        self.assertEqual(msg.header.frame_id, 'map')
        self.assertEqual(len(msg.obstacles), 1, msg)
        o = msg.obstacles[0]
        self.assertLess(math.hypot(o.center.x - OBSTACLE[0], o.center.y - OBSTACLE[1]), 0.01, o)
        self.assertLess(abs(o.radius - OBSTACLE[2]), 0.01, o)
        first_id = o.id
        self.run_for(2.0, bad=True)
        msg = self.latest()
        self.assertEqual(len(msg.obstacles), 1, msg)
        self.assertEqual(msg.obstacles[0].id, first_id)  # the same track
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < deadline:
            with self.lock:
                d = dict(self.diag)
            if int(d.get('tf_failures', 0)) > 0 and int(d.get('rejected_inputs', 0)) > 0:
                break
            self.run_for(0.5)
        self.assertGreater(int(d.get('tf_failures', 0)), 0, d)
        self.assertGreater(int(d.get('rejected_inputs', 0)), 0, d)
        self.assertGreater(int(d.get('scans', 0)), 50, d)


if __name__ == '__main__':
    rospy.init_node('obstacle_detector_check')
    rostest.rosrun('nav_tangent', 'obstacle_detector_rostest', ObstacleDetectorCheck)
