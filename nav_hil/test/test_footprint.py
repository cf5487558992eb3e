"""The footprint tool (scripts/footprint.sh, rosrun nav_hil footprint) on a short window,
inside a private network namespace of its own: it finds robot.launch's processes, sorts
them into the robot side, ROS and the emulators, measures each, and counts the topics the
drivers feed. Its figures (README, "Footprint") come from the full minute; this test
checks the tool, not the targets (no wall-clock bounds in CI). Needs root."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

NETNS_UP = 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$@"'
WORLD = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds', 'fig9.yaml')


class Footprint(unittest.TestCase):
    def test_a_short_window_on_the_emulated_robot(self):
        out = tempfile.mkdtemp(prefix='footprint_')
        self.addCleanup(shutil.rmtree, out, True)
        env = dict(os.environ, ROS_IP='127.0.0.1')
        r = subprocess.run(['unshare', '-n', 'bash', '-c', NETNS_UP, 'netns', 'rosrun', 'nav_hil', 'footprint',
                            '--world', WORLD, '--duration', '5', '--out', out, '--port', '11641'],
                           capture_output=True, text=True, timeout=180, env=env)
        print(r.stdout)
        self.assertIn(r.returncode, (0, 1), r.stderr + r.stdout)  # 1: a target missed, still a result
        with open(os.path.join(out, 'footprint.json')) as f:
            result = json.load(f)
        by_name = {p['name']: p for p in result['processes']}
        # robot.launch's manager carries the nodelets; the emulators are the hardware.
        self.assertEqual(by_name['nav_manager']['side'], 'robot', by_name)
        for name in ('mcu_emulator', 'nav200_emulator', 'lms291_emulator'):
            self.assertEqual(by_name[name]['side'], 'emulator', name)
        self.assertEqual(by_name['master']['side'], 'ros', by_name)
        manager = by_name['nav_manager']
        self.assertGreater(manager['cpu_percent_of_one_core'], 0.0, manager)
        self.assertGreater(manager['pss_mb'], 1.0, manager)
        self.assertLessEqual(manager['pss_mb'], manager['rss_mb'], manager)
        self.assertGreater(manager['threads'], 3, manager)
        self.assertGreater(manager['open_files'], 3, manager)
        totals = result['totals']['robot']
        self.assertGreaterEqual(totals['processes'], 3, result['totals'])
        self.assertAlmostEqual(result['robot_pc']['cpu_percent_of_one_core'],
                               totals['cpu_percent_of_one_core'] + result['totals']['ros']['cpu_percent_of_one_core'],
                               places=1)
        # What the drivers publish reached the observer: wheel odometry (100 Hz encoder
        # packets), the NAV200 (8 Hz), the LMS291's scans and the localizer's pose.
        rates = result['topics_per_s']
        for topic in ('/odom', '/nav200/pose', '/scan', '/pose', '/sonar'):
            self.assertGreater(rates.get(topic, 0.0), 1.0, (topic, rates))
        self.assertGreater(rates['/odom'], rates['/nav200/pose'], rates)
        self.assertEqual(result['targets']['met'], r.returncode == 0, result['targets'])

    def test_a_bad_command_line_is_refused(self):
        r = subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts',
                                                         'footprint'), '--world', '/nonexistent.yaml'],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn('no world file', r.stderr)


if __name__ == '__main__':
    unittest.main()
