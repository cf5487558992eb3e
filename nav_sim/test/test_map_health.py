"""The reflector map's health through the whole stack (issue 22, item 3): a Fig. 9 run
(run_scenario --record: the simulator, the localizer nodelet, navigation) in which, 2 s
in, reflector 3 is knocked 5 cm and reflector 6 taken away. The localizer's /diagnostics
status "reflector map" names both (moved, with its offset, and left out of the fix; not
seen), the run still reaches its goal within the SPEC's 2 cm with the localization within
1 cm; on the untouched Fig. 9 run the status says every reflector is where the map has
it."""
import os
import re
import shutil
import subprocess
import tempfile
import unittest

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')


def run(*cmd, timeout=600):
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=timeout)


def map_statuses(bag_path):
    """Every "reflector map" status recorded, in order: (level, message, values)."""
    import rosbag
    out = []
    with rosbag.Bag(bag_path) as bag:
        for _, msg, _ in bag.read_messages(topics=['/diagnostics']):
            for s in msg.status:
                if s.name.endswith('reflector map'):
                    out.append((s.level, s.message, {kv.key: kv.value for kv in s.values}))
    return out


class MapHealth(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='map_health_')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def scenario(self, name, disturbances=None):
        with open(os.path.join(WORLDS, 'fig9.yaml')) as f:
            text = f.read()
        if disturbances:
            text += 'disturbances:\n' + ''.join('  - %s\n' % d for d in disturbances)
        world = os.path.join(self.tmp, name + '.yaml')
        with open(world, 'w') as f:
            f.write(text)
        out = os.path.join(self.tmp, name)
        r = run('rosrun', 'nav_sim', 'run_scenario', '--world', world, '--out', out, '--record',
                '--progress-period', '0')
        import json
        metrics = None
        if os.path.exists(os.path.join(out, 'metrics.json')):
            with open(os.path.join(out, 'metrics.json')) as f:
                metrics = json.load(f)
        return r, metrics, map_statuses(os.path.join(out, 'run.bag'))

    def test_a_knocked_and_a_missing_reflector_are_named(self):
        r, m, statuses = self.scenario('troubled', [
            '{t: 2.0, kind: reflector_move, id: 3, dx: 0.03, dy: -0.04}',
            '{t: 2.0, kind: reflector_remove, id: 6}'])
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertTrue(m['reached'], m)
        self.assertLess(m['final_position_error_m'], 0.02)
        self.assertLess(m['loc_max_m'], 0.01)
        self.assertTrue(statuses, 'no "reflector map" status in /diagnostics')
        level, message, values = statuses[-1]
        problems = [v for k, v in values.items() if k.startswith('problem_')]
        print(level, message, problems)
        self.assertEqual(level, 1)  # WARN
        moved = [p for p in problems if p.startswith('reflector 3 moved')]
        self.assertEqual(len(moved), 1, problems)
        offset = float(re.match(r'reflector 3 moved ([\d.]+) m', moved[0]).group(1))
        self.assertAlmostEqual(offset, 0.05, delta=0.006)
        self.assertIn('left out of the fix', moved[0])
        self.assertTrue(any(p.startswith('reflector 6 not seen') for p in problems), problems)
        # (excluded_observations counts those the filter would otherwise have taken: 5 cm off,
        # the association gate already turns most away; map_health_test.cpp has a geometry
        # where it does not.)
        self.assertIn('excluded_observations', values)
        # Detected within 10 s of the move.
        first = next(i for i, s in enumerate(statuses) if any(
            v.startswith('reflector 3 moved') for k, v in s[2].items() if k.startswith('problem_')))
        self.assertLessEqual(first, 12, 'the statuses come at 1 Hz of sim time, the move at 2 s')

    def test_an_untouched_map_is_reported_as_such(self):
        r, m, statuses = self.scenario('untouched')
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertTrue(statuses)
        for level, message, values in statuses:
            self.assertEqual(level, 0, (message, values))
        self.assertEqual(statuses[-1][1], 'every reflector where the map has it')


if __name__ == '__main__':
    unittest.main()
