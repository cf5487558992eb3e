"""nav_bringup/robot.launch as a robot PC runs it, on emulated devices (robot_emulated.launch),
in both NAV200 modes: robot_launch.test under rostest (its own master), inside a private
network namespace of its own (`unshare -n`, lo up, multicast routed on it), so that the
bridge's real LCM UDP stays in it. Needs root (CI runs as root)."""
import os
import subprocess
import unittest

NETNS_UP = 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"'


def rostest_in_netns(*args):
    env = dict(os.environ, ROS_IP='127.0.0.1')
    env.pop('ROS_MASTER_URI', None)  # rostest starts a master of its own
    r = subprocess.run(['unshare', '-n', 'bash', '-c', NETNS_UP, 'netns', 'rostest', '--text',
                        'nav_hil', 'robot_launch.test'] + list(args),
                       capture_output=True, text=True, timeout=300, env=env)
    return r.returncode, r.stdout + r.stderr


class RobotLaunchOnEmulators(unittest.TestCase):
    def check(self, protocol, *extra):
        rc, out = rostest_in_netns('nav200_protocol:=' + protocol, *extra)
        lines = [line for line in out.splitlines()
                 if 'TANGENT_GOAL_IN_OBSTACLE' not in line and 'OBSTACLES_NO_TF' not in line]
        self.assertEqual(rc, 0, 'rostest robot_launch.test (%s) failed:\n%s'
                         % (protocol, '\n'.join(lines[-60:])))

    def test_positioning_mode(self):
        self.check('nav200')

    def test_landmark_mode(self):
        # Unlabelled reflectors (no landmark layout on the device), no /initialpose: the
        # localizer starts from the constellation alone (issue 19), /pose flows.
        self.check('nav350_landmark')

    def test_landmark_mode_with_device_ids(self):
        self.check('nav350_landmark', 'nav350_device_ids:=true')


if __name__ == '__main__':
    unittest.main()
