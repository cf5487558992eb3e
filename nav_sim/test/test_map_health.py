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
    return [s[1:] for s in timed_map_statuses(bag_path)]


def timed_map_statuses(bag_path):
    """Every "reflector map" status recorded, in order: (t, level, message, values)."""
    import rosbag
    out = []
    with rosbag.Bag(bag_path) as bag:
        for _, msg, t in bag.read_messages(topics=['/diagnostics']):
            for s in msg.status:
                if s.name.endswith('reflector map'):
                    out.append((t.to_sec(), s.level, s.message,
                                {kv.key: kv.value for kv in s.values}))
    return out


def map_status_stamps(bag_path):
    """(header stamp, message) of every "reflector map" status recorded, in order."""
    import rosbag
    with rosbag.Bag(bag_path) as bag:
        return [(msg.header.stamp.to_sec(), s.message)
                for _, msg, _ in bag.read_messages(topics=['/diagnostics'])
                for s in msg.status if s.name.endswith('reflector map')]


def arrival_time(bag_path, goal, within_m=0.02):
    """The first instant the true position is within within_m of goal (None: never)."""
    import rosbag
    with rosbag.Bag(bag_path) as bag:
        for _, msg, t in bag.read_messages(topics=['/ground_truth']):
            p = msg.pose.pose.position
            if ((p.x - goal[0]) ** 2 + (p.y - goal[1]) ** 2) ** 0.5 <= within_m:
                return t.to_sec()
    return None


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
        # Every 1 Hz update is in the bag: the nodelets' statuses come at the same sim
        # instant, and the manager's /diagnostics queue keeps them all
        # (nav_ros_util::DiagnosticUpdater; with diagnostic_updater's queue of 1, a recorder
        # under load kept 1-4 of 11, and "Node starting up" could be the last).
        # (The nodelets' timers call force_update(): Updater::update() skipped a tick when
        # the timer fired sooner after its tick than the time before.)
        stamps = [stamp for stamp, message in
                  map_status_stamps(os.path.join(self.tmp, 'troubled', 'run.bag'))
                  if message != 'Node starting up']
        self.assertGreaterEqual(len(stamps), 8, stamps)
        self.assertLess(stamps[0], 1.5, stamps)
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertLess(max(gaps), 1.5, ('a status was lost', stamps))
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
        r, m, _ = self.scenario('untouched')
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        bag = os.path.join(self.tmp, 'untouched', 'run.bag')
        statuses = timed_map_statuses(bag)
        self.assertTrue(statuses)
        # Fig. 9's goal (2.30, 4.40) sees reflector 8 (2.0, 0.0) only through obstacle 1
        # (2.10, 3.45, radius 0.2: the line passes 0.135 m from its centre). Standing
        # there, the robot cannot see 8, and the health rightly says so once the time
        # for "not seen" has passed (how long the run records after its arrival varies
        # with the machine's load). Until then, every status is OK and every reflector is
        # where the map has it; afterwards, reflector 8 being covered is the only problem.
        arrived = arrival_time(bag, (2.30, 4.40))
        self.assertIsNotNone(arrived, 'the robot never came within 2 cm of the goal')
        before = [s for s in statuses if s[0] <= arrived]
        self.assertTrue(before, 'no "reflector map" status before the arrival')
        for t, level, message, values in before:
            self.assertEqual(level, 0, (t, message, values))
        self.assertEqual(before[-1][2], 'every reflector where the map has it')
        for t, level, message, values in statuses:
            problems = [v for k, v in values.items() if k.startswith('problem_')]
            if level == 0:
                continue
            self.assertEqual(level, 1, (t, message, values))
            self.assertEqual(len(problems), 1, (t, problems))
            self.assertTrue(problems[0].startswith('reflector 8 not seen'), (t, problems))
            self.assertGreater(t, arrived, (t, problems))


if __name__ == '__main__':
    unittest.main()
