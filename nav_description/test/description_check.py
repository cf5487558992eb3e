#!/usr/bin/env python3
"""rostest node for description.test: robot_state_publisher's tf (from the URDF that
urdf_from_world generates) against the world file's robot and sensors sections, which this
test reads itself with PyYAML and the world format's rules (nav_world/README.md): the
defaults of keys a file leaves out, and the sonar ring's layout (count transducers evenly
over the front 180 deg, transducer i at -90 + 180 (i + 0.5) / count deg)."""
import math
import unittest

import threading

import rospy
import rostest
import yaml
from tf2_msgs.msg import TFMessage

# The world format's defaults (nav_world/README.md), for keys a world file leaves out.
SONAR_DEFAULTS = {'count': 12, 'mount_radius': 0.2, 'z': 0.3}
LMS_DEFAULTS = {'x': 0.1, 'z': 0.4}
NAV200_Z_DEFAULT = 1.2


def expected_mounts(world):
    sensors = world['sensors']
    nav = sensors['nav200']
    out = {'nav200_link': (nav['x'], nav['y'], nav.get('z', NAV200_Z_DEFAULT), nav['yaw'])}
    lms = dict(LMS_DEFAULTS, **sensors.get('lms291', {}))
    out['laser_link'] = (lms['x'], 0.0, lms['z'], 0.0)
    sonar = dict(SONAR_DEFAULTS, **sensors.get('sonar', {}))
    n, r = int(sonar['count']), sonar['mount_radius']
    for i in range(n):
        a = -math.pi / 2 + math.pi * (i + 0.5) / n
        out['sonar_%d_link' % i] = (r * math.cos(a), r * math.sin(a), sonar['z'], a)
    return out, n


class DescriptionCheck(unittest.TestCase):
    def test_tf_is_the_worlds_mounts(self):
        with open(rospy.get_param('~world')) as f:
            world = yaml.safe_load(f)
        mounts, count = expected_mounts(world)
        # robot_state_publisher sends the fixed joints on /tf_static (latched).
        got, lock, done = {}, threading.Lock(), threading.Event()

        def on_static(msg):
            with lock:
                for t in msg.transforms:
                    got[t.child_frame_id] = t
                if all(f in got for f in mounts):
                    done.set()
        sub = rospy.Subscriber('/tf_static', TFMessage, on_static)
        self.assertTrue(done.wait(20.0), 'tf_static lacks %s' % sorted(set(mounts) - set(got)))
        sub.unregister()
        for frame, (x, y, z, yaw) in sorted(mounts.items()):
            t = got[frame]
            self.assertEqual(t.header.frame_id, 'base_link', frame)
            tr, q = t.transform.translation, t.transform.rotation
            got_yaw = 2.0 * math.atan2(q.z, q.w)
            self.assertAlmostEqual(tr.x, x, places=6, msg=frame + ' x')
            self.assertAlmostEqual(tr.y, y, places=6, msg=frame + ' y')
            self.assertAlmostEqual(tr.z, z, places=6, msg=frame + ' z')
            self.assertAlmostEqual(math.remainder(got_yaw - yaw, 2 * math.pi), 0.0, places=6,
                                   msg=frame + ' yaw')
            self.assertAlmostEqual(q.x, 0.0, places=9, msg=frame + ' roll/pitch')
            self.assertAlmostEqual(q.y, 0.0, places=9, msg=frame + ' roll/pitch')
        # No transducer beyond the world's count, and nothing but the expected frames.
        self.assertNotIn('sonar_%d_link' % count, got)
        self.assertEqual(sorted(got), sorted(mounts))
        # The wheels at +-wheel_base/2 (their joints are continuous: no tf without
        # /joint_states, so the URDF is read from the parameter).
        urdf = rospy.get_param('/robot_description')
        half = world['robot']['wheel_base'] / 2.0
        r = world['robot']['wheel_radius']
        self.assertIn('<origin xyz="0 %.9g %.9g"' % (half, r), urdf)
        self.assertIn('<origin xyz="0 %.9g %.9g"' % (-half, r), urdf)


if __name__ == '__main__':
    rospy.init_node('description_check')
    rostest.rosrun('nav_description', 'description_check', DescriptionCheck)
