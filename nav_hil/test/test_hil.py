"""Hardware in the loop over real LCM UDP between processes, each test inside a private
network namespace of its own (`unshare -n`, then lo up and a multicast route on it:
../shared/ROS_ON_DEBIAN.md, item 9), so nothing is sent onto the machine's network.
Needs root (CI runs as root). The work is done by hil_helper.py inside the namespace."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HELPER = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'hil_helper.py')


def run_in_netns(test, mode):
    out = tempfile.mkdtemp(prefix='hil_%s_' % mode)
    test.addCleanup(shutil.rmtree, out, True)
    r = subprocess.run(['unshare', '-n', sys.executable, HELPER, mode, out],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, 'hil_helper %s failed (%d):\n%s\n%s' % (mode, r.returncode, r.stdout[-3000:],
                                                                    r.stderr[-3000:])
    with open(os.path.join(out, 'result.json')) as f:
        return json.load(f), out


class HardwareInTheLoop(unittest.TestCase):
    def test_killing_the_bridge_stops_the_motors_within_the_watchdog_period(self):
        r, out = run_in_netns(self, 'watchdog')
        print(json.dumps(r))
        self.assertGreater(r['speed_before_kill_mps'], 0.25, r)  # the wheels did turn
        # Watchdog 0.3 s; status every 0.1 s.
        self.assertIsNotNone(r['watchdog_tripped_after_s'], r)
        self.assertLessEqual(r['watchdog_tripped_after_s'], 0.3 + 0.1 + 0.05, r)
        # Braked to < 5 mm/s over 50 ms: the 0.3 s period, then the trip's 5.5 mm of
        # coasting (0.276 m/s x tau 0.02 s) under one tick in the window, 0.05 + 3.1 tau
        # = 0.11 s (0.134 s at worst: simulated, packets 10 +- 0.5 ms apart), and 0.016 s
        # for the machine. (Over one 10 ms packet period a late last tick reads 23 mm/s,
        # and the brake's exponential tail put it 0.17 s after the trip in one CI run.)
        self.assertIsNotNone(r['stopped_after_s'], r)
        self.assertLessEqual(r['stopped_after_s'], 0.3 + 0.1 + 0.05, r)

    def test_fig8_with_30_percent_packet_loss_and_its_lcm_log_replayed(self):
        r, out = run_in_netns(self, 'route')
        print(json.dumps({k: v for k, v in r.items() if k != 'run_scenario_stderr'}))
        self.assertEqual(r['run_scenario_exit'], 0, r)
        m = r['metrics']
        self.assertTrue(m['reached'], m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        self.check_loss(r)
        # The latencies the bridge measures (diagnostics, and its summary line at unload):
        # recorded, not bounded here (wall-clock figures; nav_drivers' README quotes them).
        b = r['bridge']
        for path in ('LCM -> ROS', 'wheel_cmd -> LCM'):
            p50, p99 = b[path + ' latency p50 (us)'], b[path + ' latency p99 (us)']
            self.assertGreater(p50, 0.0, b)
            self.assertLessEqual(p50, p99, b)
        self.assertEqual(len(r['latency']), 1, r['latency'])
        # The replayed log gives the live /odom, pose for pose.
        self.assertIsNotNone(r['offset'], r)
        self.assertGreater(r['compared'], 0.9 * r['live_odom'], r)
        self.assertLess(r['max_difference_m'], 1e-9, r)

    def check_loss(self, r):
        """The 30 % loss happened, both ways. The emulator's own counts are within 4 sigma
        of the binomial spread for their number of packets; so is what lcm-logger saw on
        the wire: encoder seq numbers missing (the emulator's drops on its way out), while
        command seq numbers are all there (the bridge sends every one; the emulator drops
        on receipt) but for what the logger itself misses on a busy machine (measured 0 and
        4 of 824), and every command on the wire up to the last one the emulator received
        is counted by it."""
        def expect_binomial(lost, n, what):
            self.assertGreater(n, 300, what)
            self.assertLessEqual(abs(lost / n - 0.3), 4 * (0.3 * 0.7 / n) ** 0.5, what)

        e = r['emulator']
        self.assertIsNotNone(e, 'no counts from mcu_emulator in roslaunch.log')
        expect_binomial(e['commands_lost'], e['commands'], ('commands', e))
        expect_binomial(e['uplink_lost'], e['uplink'], ('uplink', e))
        encoders, commands = r['wire']['NAV_ENCODERS'], r['wire']['NAV_MOTOR_CMD']
        expect_binomial(encoders['span'] - encoders['seen'], encoders['span'], ('encoders', encoders))
        # The bridge's own count of the encoder packets it never got (sequence gaps), in
        # its own window (it loads after the logger starts, so a busy machine shortens
        # that window by seconds, and its last diagnostics are up to a period old): the
        # same binomial loss among the packets it accepted and the gaps between them, and
        # no more gaps than the wire shows missing over the whole run but for packets the
        # logger had and the bridge lost on a busy machine (5 % + 5; measured up to 1.01).
        b = r['bridge']
        self.assertIsNotNone(b, 'no bridge diagnostics in run.bag')
        gaps, accepted = b['BRIDGE_SEQ_GAP_ENCODERS'], b['encoder packets accepted']
        expect_binomial(gaps, gaps + accepted, ('bridge encoders', b))
        self.assertLessEqual(gaps, 1.05 * (encoders['span'] - encoders['seen']) + 5, (b, encoders))
        self.assertGreater(commands['span'], 300, commands)
        self.assertLessEqual(commands['span'] - commands['seen'], 0.02 * commands['span'], commands)
        # Up to the last command the emulator received: the bridge's last commands, sent
        # while roslaunch stops the emulator first, are on the wire but never arrive
        # (measured once: 884 on the wire, 883 received).
        self.assertGreaterEqual(e['last_command_seq'], 300, e)
        self.assertLessEqual(commands['seen_upto'], e['commands'], (commands, e))

if __name__ == '__main__':
    unittest.main()
