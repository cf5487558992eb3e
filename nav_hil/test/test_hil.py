"""Hardware in the loop over real LCM UDP between processes, each test inside a private
network namespace of its own (`unshare -n`, then lo up and a multicast route on it:
../shared/ROS_ON_DEBIAN.md, item 9), so nothing is sent onto the machine's network.
Needs root (CI runs as root). The work is done by hil_helper.py inside the namespace."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HELPER = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'hil_helper.py')


def run_in_netns(mode):
    out = tempfile.mkdtemp(prefix='hil_%s_' % mode)
    r = subprocess.run(['unshare', '-n', sys.executable, HELPER, mode, out],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, 'hil_helper %s failed (%d):\n%s\n%s' % (mode, r.returncode, r.stdout[-3000:],
                                                                    r.stderr[-3000:])
    with open(os.path.join(out, 'result.json')) as f:
        return json.load(f), out


class HardwareInTheLoop(unittest.TestCase):
    def test_killing_the_bridge_stops_the_motors_within_the_watchdog_period(self):
        r, out = run_in_netns('watchdog')
        print(json.dumps(r))
        self.assertGreater(r['speed_before_kill_mps'], 0.25, r)  # the wheels did turn
        # Watchdog 0.3 s; status every 0.1 s.
        self.assertIsNotNone(r['watchdog_tripped_after_s'], r)
        self.assertLessEqual(r['watchdog_tripped_after_s'], 0.3 + 0.1 + 0.05, r)
        # Braked to < 5 mm/s: the 0.3 s period plus five brake time constants (0.02 s).
        self.assertIsNotNone(r['stopped_after_s'], r)
        self.assertLessEqual(r['stopped_after_s'], 0.3 + 0.1 + 0.05, r)

    def test_fig8_with_30_percent_packet_loss_and_its_lcm_log_replayed(self):
        r, out = run_in_netns('route')
        print(json.dumps({k: v for k, v in r.items() if k != 'run_scenario_stderr'}))
        self.assertEqual(r['run_scenario_exit'], 0, r)
        m = r['metrics']
        self.assertTrue(m['reached'], m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        # The replayed log gives the live /odom, pose for pose.
        self.assertIsNotNone(r['offset'], r)
        self.assertGreater(r['compared'], 0.9 * r['live_odom'], r)
        self.assertLess(r['max_difference_m'], 1e-9, r)


if __name__ == '__main__':
    unittest.main()
