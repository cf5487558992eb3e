"""replay_run on a recorded Fig. 9 run (run_scenario --record, obstacle detection on the
laser and the sonar ring): the recording keeps what a replay needs beside the bag; the
localizer, detector, planner and controller replayed on it (no simulator) give the recorded
obstacles, plans, poses and commands back within replay_run's tolerances; a replay on a
reflector map 5 cm off is caught (one reflector moved 5 cm is not: the localizer gives it
little weight and the poses stay within 1 mm), and so is a parameter the live run had
otherwise; a directory without a recording is refused
by name."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import yaml

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')


def run(*cmd, timeout=600):
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=timeout)


class ReplayRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='replay_run_')
        cls.rec = os.path.join(cls.tmp, 'rec')
        cls.recorded = run('rosrun', 'nav_sim', 'run_scenario', '--world', os.path.join(WORLDS, 'fig9.yaml'),
                           '--out', cls.rec, '--record', '--progress-period', '0')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def replay(self, run_dir, name, rate=1.0):
        out = os.path.join(self.tmp, name)
        r = run('rosrun', 'nav_sim', 'replay_run', run_dir, '--out', out, '--rate', str(rate))
        metrics = None
        if os.path.exists(os.path.join(out, 'metrics.json')):
            with open(os.path.join(out, 'metrics.json')) as f:
                metrics = json.load(f)
        return r, metrics

    def test_the_recording_keeps_what_a_replay_needs(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        with open(os.path.join(self.rec, 'run_info.json')) as f:
            info = json.load(f)
        self.assertEqual(info['bag'], 'run.bag')
        with open(os.path.join(self.rec, 'params.yaml')) as f:
            params = yaml.safe_load(f)
        for node in ('localizer', 'obstacle_detector', 'planner', 'controller'):
            self.assertIn(node, params)
        self.assertTrue(info['version'].startswith(('git ', 'nav_sim ')), info)
        with open(os.path.join(WORLDS, 'fig9.yaml')) as a, open(os.path.join(self.rec, info['world_copy'])) as b:
            self.assertEqual(a.read(), b.read())

    def test_the_replay_gives_the_recorded_run_back(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        r, m = self.replay(self.rec, 'replay')
        if os.environ.get('NAV_TOOLING_ONCE') and r.returncode == 2:
            # Under ASan (scripts/sanitize.sh) the nodelets run several times slower than
            # live, so the detector meets the scans' transforms at other instants (a CI run
            # at 7413af5: an obstacle 5.6 mm off, against the 5 mm the plain build holds).
            # This stage checks that every nodelet runs the replay through without a memory
            # error; the tolerances are the plain build's to check.
            self.assertIn('REPLAY_DIFFERS', r.stderr)
            self.assertTrue(m and m['commands']['recorded'] > 500, m)
            return
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        print(json.dumps({k: m[k] for k in ('commands', 'poses', 'plans', 'obstacles')}))
        self.assertEqual(m['failed'], [])
        self.assertEqual(m['parameter_differences'], [])  # the same launch, the same parameters
        # Not an empty comparison: the whole run came back through every component.
        self.assertGreaterEqual(m['commands']['matched'], 0.95 * m['commands']['recorded'])
        self.assertGreater(m['commands']['recorded'], 500)
        self.assertGreaterEqual(m['poses']['matched'], 0.95 * m['poses']['recorded'])
        self.assertGreaterEqual(m['plans']['replayed'], 2)  # the route, then replans round both obstacles
        self.assertEqual(m['obstacles']['replayed'], 2)
        self.assertEqual(m['obstacle_source'], 'detector')

    @unittest.skipIf(os.environ.get('NAV_TOOLING_ONCE'), 'the comparison logic is Python: the plain build checks it '
                     '(scripts/sanitize.sh)')
    def test_a_map_5_cm_off_is_caught(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        moved = os.path.join(self.tmp, 'shifted')
        shutil.copytree(self.rec, moved, ignore=shutil.ignore_patterns('ros_home'))
        with open(os.path.join(moved, 'world.yaml')) as f:
            world = yaml.safe_load(f)
        for reflector in world['reflectors']:  # a map 5 cm off: the wrong survey
            reflector['x'] += 0.05
        with open(os.path.join(moved, 'world.yaml'), 'w') as f:
            yaml.safe_dump(world, f)
        # ... and a parameter the live run had otherwise (a config file edited since).
        with open(os.path.join(moved, 'params.yaml')) as f:
            params = yaml.safe_load(f)
        params['controller']['lookahead_m'] += 0.05
        with open(os.path.join(moved, 'params.yaml'), 'w') as f:
            yaml.safe_dump(params, f)
        r, m = self.replay(moved, 'replay_moved', rate=4.0)  # off by centimetres: no need for the pace
        self.assertEqual(r.returncode, 2, r.stderr[-3000:])
        self.assertIn('REPLAY_DIFFERS: poses', r.stderr)
        self.assertTrue(any(line.startswith('poses') for line in m['failed']), m['failed'])
        self.assertEqual(len(m['parameter_differences']), 1, m['parameter_differences'])
        self.assertIn('/controller/lookahead_m: recorded', m['parameter_differences'][0])
        self.assertIn('REPLAY_PARAMETERS: /controller/lookahead_m', r.stderr)

    def test_a_directory_without_a_recording(self):
        empty = tempfile.mkdtemp(dir=self.tmp)
        r = run('rosrun', 'nav_sim', 'replay_run', empty, '--out', os.path.join(self.tmp, 'none'), timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn('REPLAY_NO_RUN', r.stderr)
        self.assertIn('run_scenario --record', r.stderr)


if __name__ == '__main__':
    unittest.main()
