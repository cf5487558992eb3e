"""The reflector survey end to end (issue 22): the README's drive (survey_drive.yaml, three
laps, about 90 s) recorded by run_scenario --record (the simulator, the whole stack, rosbag),
then `rosrun nav_kalman survey_reflectors` on the bag from the shipped starting map
survey_drive_rough.yaml (0.3 m off, anchors 1 and 5 exact): every reflector back within 2
mm of the simulator's true one, the surveyed world file loads and keeps the rest of the
file, the JSON report written and the PNG drawn from it (nav_sim's render_survey, called by
survey_reflectors); from a partial map the missing reflector is found; localize_bag on the
surveyed map gives the poses it gives on the true map within 2 mm. Bad command lines are
refused by name. Also survey_eval, the 10-seed evaluation the README quotes, on 2 seeds of
60 s.

Why three laps and not one: on one lap the sigmas are up to 0.8 mm (reflector 7, seen
close only from the first leg), so 2 mm is 2.5 sigma and a drive recorded on a busy
machine surveyed it to 2.06-2.31 mm (CI at 6368b40 and 2 of 3 runs here); on three laps
the largest sigma is 0.48 mm and the worst reflector 0.50-0.86 mm (4 recordings, 3 of
them beside a busy loop)."""
import json
import math
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import yaml

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')
ANCHORS = (1, 5)
# Under ASan (scripts/sanitize.sh) the recorded drive is not the plain build's (the
# instrumented stack runs it at another pace: a run at b8fb64e surveyed reflector 3 to 2.7
# mm): there the tools must run through without a memory error, and the accuracy is the
# plain build's to check (survey_test.cpp holds the core to it under ASan too, on fixed
# data). Not investigated further.
ACCURACY_HERE = not os.environ.get('NAV_TOOLING_ONCE')


def run(*cmd, timeout=600):
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=timeout)


def reflectors(path):
    with open(path) as f:
        return {r['id']: (r['x'], r['y']) for r in yaml.safe_load(f)['reflectors']}


class Survey(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='survey_')
        cls.world = os.path.join(WORLDS, 'survey_drive.yaml')
        cls.truth = reflectors(cls.world)
        cls.rough = os.path.join(WORLDS, 'survey_drive_rough.yaml')
        if not ACCURACY_HERE:
            # Under ASan only that the tools run through counts: one lap of the three is enough.
            with open(cls.world) as f:
                text = f.read()
            lap = '[{x: 3.80, y: 1.20}, {x: 3.80, y: 4.30}, {x: 1.20, y: 4.30}, {x: 1.20, y: 1.20}]'
            short = re.sub(r'^route: .*$', 'route: ' + lap, text, flags=re.M)
            assert short != text
            cls.world = os.path.join(cls.tmp, 'one_lap.yaml')
            with open(cls.world, 'w') as f:
                f.write(short)
        cls.rec = os.path.join(cls.tmp, 'rec')
        cls.recorded = run('rosrun', 'nav_sim', 'run_scenario', '--world', cls.world, '--out', cls.rec,
                           '--record', '--progress-period', '0')
        cls.bag = os.path.join(cls.rec, 'run.bag')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def survey(self, world, out, *extra, bag=None):
        return run('rosrun', 'nav_kalman', 'survey_reflectors', bag or self.bag, '--world', world, '--out', out,
                   '--anchors', ','.join(map(str, ANCHORS)), *extra, timeout=120)

    def describe(self, residuals):
        """Each outlier or unassociated observation with the robot's true motion then, so
        that a failure says where to look (a stop-31 simulator bug showed as outliers
        during turns on the spot at 2.3-2.5 rad/s)."""
        import rosbag
        with rosbag.Bag(self.bag) as b:
            truth = [(m.header.stamp.to_sec(), m.twist.twist.linear.x, m.twist.twist.angular.z)
                     for _, m, _ in b.read_messages(topics=['/ground_truth'])]
        lines = []
        for t, rid, dr, db, outlier in residuals[:20]:
            near = min(truth, key=lambda q: abs(q[0] - t)) if truth else (t, float('nan'), float('nan'))
            lines.append('t %.3f s reflector %d %s: range %+.4f m, bearing %+.5f rad; robot %.3f m/s, %.3f rad/s' % (
                t, rid, 'outlier' if outlier else 'unassociated', dr, db, near[1], near[2]))
        return '\n'.join(lines)

    def test_a_map_0_3_m_off_comes_back_within_2_mm(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        out = os.path.join(self.tmp, 'surveyed.yaml')
        r = self.survey(self.rough, out)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertIn('of the drive solved', r.stderr)  # progress
        got = reflectors(out)
        self.assertEqual(sorted(got), sorted(self.truth))
        for rid, (x, y) in self.truth.items():
            e = math.hypot(got[rid][0] - x, got[rid][1] - y)
            print('reflector %d: %.2f mm from the truth' % (rid, 1000 * e))
            if not ACCURACY_HERE:
                continue
            self.assertLess(e, 0.002, 'reflector %d' % rid)
        with open(out) as f:
            text = f.read()
        self.assertIn('# Realistic odometry', text)  # the rest of the file as it was
        self.assertRegex(text, r'\{id: 2, x: [-\d.]+, y: [-\d.]+\}  # sigma [\d.]+ / [\d.]+ mm, \d+ observations')
        self.assertIn('{id: 1, x: 0.0000, y: 1.0000}  # anchor', text)
        with open(os.path.join(self.tmp, 'surveyed_report.json')) as f:
            report = json.load(f)
        bad = [r for r in report['residuals'] if r[4] or r[1] < 0]
        self.assertEqual(report['outliers'] + report['unassociated'], 0, self.describe(bad))
        self.assertAlmostEqual(report['reduced_chi2'], 1.0, delta=0.2)
        by_id = {r['id']: r for r in report['reflectors']}
        for rid in self.truth:
            if rid in ANCHORS:
                self.assertTrue(by_id[rid]['anchor'])
                continue
            self.assertGreater(by_id[rid]['observations'], 100)
            self.assertGreater(by_id[rid]['sigma_major_m'], 0.0)
            self.assertLess(by_id[rid]['sigma_major_m'], 0.002)
            self.assertAlmostEqual(by_id[rid]['moved_m'], 0.3, delta=0.003)
        png = os.path.join(self.tmp, 'surveyed_report.png')
        with open(png, 'rb') as f:
            self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n')
        self.assertGreater(os.path.getsize(png), 20000)
        artifacts = os.environ.get('NAV_ARTIFACTS_DIR')
        if artifacts:
            shutil.copy(png, os.path.join(artifacts, 'survey_report.png'))

        # The localizer on the surveyed map: the poses of the true map within the 2 mm the
        # reflectors are held to (measured on this drive: median 0.27, max 0.49 mm; the
        # 10-seed evaluation compares the accuracy against the truth).
        poses = {}
        for name, world in (('true', self.world), ('surveyed', out)):
            bag = os.path.join(self.tmp, 'localized_%s.bag' % name)
            lr = run('rosrun', 'nav_kalman', 'localize_bag', self.bag, bag, '--world', world, timeout=120)
            self.assertEqual(lr.returncode, 0, lr.stderr[-2000:])
            import rosbag
            with rosbag.Bag(bag) as b:
                poses[name] = {m.header.stamp.to_nsec(): (m.pose.pose.position.x, m.pose.pose.position.y)
                               for _, m, _ in b.read_messages(topics=['/pose'])}
        common = sorted(set(poses['true']) & set(poses['surveyed']))
        self.assertGreater(len(common), 1000)
        d = sorted(math.hypot(poses['true'][t][0] - poses['surveyed'][t][0],
                              poses['true'][t][1] - poses['surveyed'][t][1]) for t in common[200:])
        print('localizer, surveyed against true map: median %.3f mm, max %.3f mm' % (
            1000 * d[len(d) // 2], 1000 * d[-1]))
        if ACCURACY_HERE:
            self.assertLess(d[-1], 0.002)

    def test_a_reflector_missing_from_the_map_is_found(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        with open(self.rough) as f:
            text = f.read()
        partial = os.path.join(self.tmp, 'partial.yaml')
        with open(partial, 'w') as f:
            f.write(re.sub(r'^  - \{id: 3,.*\n', '', text, flags=re.M))
        out = os.path.join(self.tmp, 'found.yaml')
        r = self.survey(partial, out)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertIn('reflector 9 is new', r.stderr)
        got = reflectors(out)
        self.assertEqual(sorted(got), [1, 2, 4, 5, 6, 7, 8, 9])
        if ACCURACY_HERE:
            self.assertLess(math.hypot(got[9][0] - self.truth[3][0], got[9][1] - self.truth[3][1]), 0.002)
        with open(out) as f:
            self.assertIn('NEW: not in the starting map', f.read())

    def test_bad_command_lines(self):
        r = run('rosrun', 'nav_kalman', 'survey_reflectors', self.bag, '--world', self.rough, '--out',
                os.path.join(self.tmp, 'x.yaml'), '--anchors', '1')
        self.assertEqual(r.returncode, 2)
        self.assertIn('--anchors: give two or three reflector ids', r.stderr)
        r = run('rosrun', 'nav_kalman', 'survey_reflectors', self.bag, '--world', self.rough, '--out',
                os.path.join(self.tmp, 'x.yaml'), '--anchors', '1,42')
        self.assertEqual(r.returncode, 1)
        self.assertIn('SURVEY_ANCHORS: anchor 42 is not in', r.stderr)
        r = run('rosrun', 'nav_kalman', 'survey_reflectors', os.path.join(self.tmp, 'none.bag'), '--world',
                self.rough, '--out', os.path.join(self.tmp, 'x.yaml'), '--anchors', '1,5')
        self.assertEqual(r.returncode, 1)
        self.assertIn('none.bag', r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'x.yaml')))
        # The PNG's renderer on something that is not a survey report.
        r = run('rosrun', 'nav_sim', 'render_survey', self.rough, os.path.join(self.tmp, 'x.png'))
        self.assertEqual(r.returncode, 1)
        self.assertIn('not a survey report', r.stderr)

    def test_the_recording_starts_at_the_start_and_a_late_one_is_refused(self):
        self.assertEqual(self.recorded.returncode, 0, self.recorded.stderr[-3000:])
        # The simulator's clock waited for the recorder on /joint_states as well (beside the
        # localizer): the wheel data begins with the drive.
        import rosbag
        with rosbag.Bag(self.bag) as b:
            first = {}
            for topic, m, _ in b.read_messages(topics=['/joint_states', '/nav200/reflectors']):
                first.setdefault(topic, m.header.stamp.to_sec())
                if len(first) == 2:
                    break
        self.assertLess(first['/joint_states'], 0.05)
        self.assertLess(first['/nav200/reflectors'], 0.2)
        # A bag whose wheel data begins 3 s into the drive: the world's start is not where
        # it begins, and the survey says so instead of solving from the wrong place.
        late = os.path.join(self.tmp, 'late.bag')
        f = run('rosbag', 'filter', self.bag, late,
                "topic != '/joint_states' or m.header.stamp.to_sec() > 3.0")
        self.assertEqual(f.returncode, 0, f.stderr[-2000:])
        r = self.survey(self.rough, os.path.join(self.tmp, 'late.yaml'), bag=late)
        self.assertEqual(r.returncode, 1, r.stderr[-2000:])
        self.assertRegex(r.stderr, r'SURVEY_NO_START: the bag.s wheel data begins 3\.\d s after its first')
        self.assertFalse(os.path.exists(os.path.join(self.tmp, 'late.yaml')))

    def test_the_evaluation_meets_the_targets_on_two_short_seeds(self):
        r = run('rosrun', 'nav_sim', 'survey_eval', '--world', os.path.join(WORLDS, 'fig9.yaml'), '--seeds', '2',
                '--duration', '60')
        print(r.stdout)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn('targets met', r.stdout)
        self.assertEqual(len(re.findall(r'^\s+\d+\s+[\d.]+', r.stdout, flags=re.M)), 2)


if __name__ == '__main__':
    unittest.main()
