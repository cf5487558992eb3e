#!/usr/bin/env python3
"""rostest node for robot_launch.test: nav_bringup/robot.launch, included unchanged by
robot_emulated.launch, came up as a whole on the emulated devices:

- every nodelet robot.launch loads is in the manager, and its node is registered;
- every parameter file robot.launch loads is on the parameter server, key by key, under
  the node's private namespace (values may be the launch file's overrides), and the NAV200
  mode's localizer setting follows ~nav200_protocol;
- tf holds map -> odom -> base_link -> nav200_link, laser_link and every sonar_i_link;
- the drivers feed the localizer: /odom (the LCM bridge), /nav200/pose (positioning mode)
  or /nav200/reflectors (landmark mode), /scan (the LMS291 driver), /pose (the localizer).
"""
import os
import threading
import time
import unittest

import rosgraph
import rosnode
import rospkg
import rospy
import rostest
import yaml
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage

NODELETS = ['/bridge', '/nav200', '/lms291', '/localizer', '/obstacle_detector', '/planner',
            '/controller']
CONFIGS = {
    '/bridge': ('nav_drivers', 'config/bridge.yaml'),
    '/nav200': ('nav_drivers', 'config/nav200.yaml'),
    '/lms291': ('nav_drivers', 'config/lms291.yaml'),
    '/localizer': ('nav_kalman', 'config/localizer.yaml'),
    '/obstacle_detector': ('nav_tangent', 'config/obstacle_detector.yaml'),
    '/planner': ('nav_tangent', 'config/planner.yaml'),
    '/controller': ('nav_fuzzy', 'config/controller.yaml'),
}
TIMEOUT_S = 40.0


def wait_for(predicate, timeout_s):
    end = time.time() + timeout_s
    while time.time() < end and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.2)
    return predicate()


class RobotLaunchCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('robot_launch_check')
        cls.protocol = rospy.get_param('~nav200_protocol', 'nav200')
        with open(rospy.get_param('~world')) as f:
            world = yaml.safe_load(f)
        cls.sonar_count = int(world['sensors'].get('sonar', {}).get('count', 12))

    def test_every_nodelet_is_loaded_and_registered(self):
        # Loaded and running in the manager: each nodelet's output topic is advertised by
        # the manager's process (a loader whose load failed would have died, and taken the
        # test with it: every node of robot_emulated.launch is required).
        outputs = {'/bridge': '/odom', '/lms291': '/scan', '/localizer': '/pose',
                   '/obstacle_detector': '/obstacles', '/planner': '/plan',
                   '/controller': '/wheel_cmd',
                   '/nav200': '/nav200/pose' if self.protocol == 'nav200' else '/nav200/reflectors'}
        master = rosgraph.Master('/robot_launch_check')

        def advertised():
            pubs = {topic: set(nodes) for topic, nodes in master.getSystemState()[0]}
            return {n: t for n, t in outputs.items() if '/nav_manager' not in pubs.get(t, ())}
        self.assertTrue(wait_for(lambda: not advertised(), TIMEOUT_S),
                        'not advertised by /nav_manager: %s' % advertised())
        nodes = set(rosnode.get_node_names())
        expected = set(NODELETS) | {'/nav_manager', '/robot_state_publisher'}
        self.assertTrue(expected <= nodes, 'not registered: %s' % sorted(expected - nodes))

    def test_every_parameter_file_is_loaded(self):
        rp = rospkg.RosPack()
        master = rosgraph.Master('/robot_launch_check')
        names = set(master.getParamNames())
        for node, (pkg, rel) in sorted(CONFIGS.items()):
            with open(os.path.join(rp.get_path(pkg), rel)) as f:
                keys = yaml.safe_load(f) or {}
            missing = [k for k in keys if '%s/%s' % (node, k) not in names]
            self.assertEqual(missing, [], '%s: %s/%s not loaded' % (node, pkg, rel))
        self.assertIn('/robot_description', names)
        self.assertEqual(rospy.get_param('/nav200/protocol'), self.protocol)
        self.assertEqual(rospy.get_param('/localizer/nav200_pose_mode'),
                         'always' if self.protocol == 'nav200' else 'never')
        self.assertFalse(rospy.get_param('/use_sim_time'))

    def test_tf_holds_the_robot_and_its_sensors(self):
        edges, lock = {}, threading.Lock()

        def on_tf(msg):
            with lock:
                for t in msg.transforms:
                    edges[t.child_frame_id] = t.header.frame_id
        subs = [rospy.Subscriber('/tf', TFMessage, on_tf),
                rospy.Subscriber('/tf_static', TFMessage, on_tf)]
        wanted = {'odom': 'map', 'base_link': 'odom', 'nav200_link': 'base_link',
                  'laser_link': 'base_link'}
        wanted.update({'sonar_%d_link' % i: 'base_link' for i in range(self.sonar_count)})

        def complete():
            with lock:
                return all(edges.get(c) == p for c, p in wanted.items())
        ok = wait_for(complete, TIMEOUT_S)
        for s in subs:
            s.unregister()
        with lock:
            wrong = {c: edges.get(c) for c, p in wanted.items() if edges.get(c) != p}
        self.assertTrue(ok, 'tf parent of each frame (None: missing): %s' % wrong)

    def test_the_drivers_feed_the_localizer(self):
        got = {}

        def seen(topic):
            def cb(_msg):
                got[topic] = got.get(topic, 0) + 1
            return cb
        nav_topic, nav_type = (('/nav200/pose', PoseWithCovarianceStamped)
                               if self.protocol == 'nav200' else
                               ('/nav200/reflectors', None))
        if nav_type is None:
            from nav_stack_msgs.msg import ReflectorScan
            nav_type = ReflectorScan
        topics = [('/odom', Odometry), (nav_topic, nav_type), ('/scan', LaserScan),
                  ('/pose', PoseWithCovarianceStamped)]
        subs = [rospy.Subscriber(t, ty, seen(t)) for t, ty in topics]
        ok = wait_for(lambda: all(got.get(t, 0) >= 3 for t, _ in topics), TIMEOUT_S)
        for s in subs:
            s.unregister()
        self.assertTrue(ok, 'messages per topic: %s' % {t: got.get(t, 0) for t, _ in topics})


if __name__ == '__main__':
    rostest.rosrun('nav_hil', 'robot_launch_check', RobotLaunchCheck)
