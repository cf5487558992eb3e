"""`rosrun nav_tangent plan` on the shipped worlds and on bad input (no master)."""
import json
import math
import os
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
WORLDS = os.path.join(HERE, '..', '..', 'nav_world', 'worlds')


def plan_binary():
    # catkin's devel space: <devel>/lib/nav_tangent/plan, found through CMAKE_PREFIX_PATH.
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(':'):
        candidate = os.path.join(prefix, 'lib', 'nav_tangent', 'plan')
        if os.path.isfile(candidate):
            return candidate
    raise RuntimeError('plan binary not found in CMAKE_PREFIX_PATH')


def run(*args):
    return subprocess.run([plan_binary()] + list(args), capture_output=True, text=True,
                          timeout=60)


def load_world_points(name):
    return os.path.join(WORLDS, name)


class PlanCliTest(unittest.TestCase):
    def check_path(self, out, start, goal):
        self.assertEqual(set(out.keys()), {'length', 'path', 'segments'})
        pts = out['path']
        self.assertAlmostEqual(pts[0][0], start[0], places=9)
        self.assertAlmostEqual(pts[0][1], start[1], places=9)
        self.assertAlmostEqual(pts[-1][0], goal[0], places=9)
        self.assertAlmostEqual(pts[-1][1], goal[1], places=9)
        total = 0.0
        for a, b in zip(pts, pts[1:]):
            step = math.hypot(b[0] - a[0], b[1] - a[1])
            self.assertLessEqual(step, 0.01 + 1e-9)
            total += step
        # The polyline through the samples is at most the path's length.
        self.assertLessEqual(total, out['length'] + 1e-9)
        self.assertGreater(total, out['length'] * 0.999)
        self.assertAlmostEqual(sum(s['length'] for s in out['segments']), out['length'], places=9)

    def test_fig9_exact_and_paper(self):
        world = load_world_points('fig9.yaml')
        exact = run('--world', world)
        self.assertEqual(exact.returncode, 0, exact.stderr)
        e = json.loads(exact.stdout)
        self.check_path(e, (2.55, 0.95), (2.30, 4.40))
        self.assertIn('arc', [s['type'] for s in e['segments']])
        for s in e['segments']:
            if s['type'] == 'arc':
                self.assertAlmostEqual(s['radius'], 0.50, places=9)  # 0.20 + 0.30
        paper = run('--world', world, '--method', 'paper')
        self.assertEqual(paper.returncode, 0, paper.stderr)
        p = json.loads(paper.stdout)
        self.check_path(p, (2.55, 0.95), (2.30, 4.40))
        self.assertEqual({s['type'] for s in p['segments']}, {'line'})
        self.assertGreaterEqual(p['length'], e['length'])
        # Both obstacles block the straight line (SPEC): the path is longer than it.
        self.assertGreater(e['length'], math.hypot(2.30 - 2.55, 4.40 - 0.95) + 0.01)

    def test_fig8_route(self):
        r = run('--world', load_world_points('fig8.yaml'))
        self.assertEqual(r.returncode, 0, r.stderr)
        out = json.loads(r.stdout)
        self.check_path(out, (1.80, 3.60), (2.70, 4.25))
        expected = math.hypot(0.55, -2.45) + math.hypot(0.35, 3.10)
        self.assertAlmostEqual(out['length'], expected, places=9)

    def test_bad_input_gives_one_line_and_nonzero_exit(self):
        with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
            f.write(open(load_world_points('fig9.yaml')).read().replace(
                'goal: {x: 2.30, y: 4.40}', 'goal: {x: 2.10, y: 3.50}'))
            inside = f.name
        cases = [
            (['--world', '/nonexistent.yaml'], 'cannot open'),
            (['--world', inside], 'TANGENT_GOAL_IN_OBSTACLE'),
            (['--world', load_world_points('fig9.yaml'), '--method', 'magic'], '--method'),
            (['--frobnicate'], 'unknown argument'),
            ([], '--world is required'),
        ]
        for args, needle in cases:
            r = run(*args)
            self.assertNotEqual(r.returncode, 0, args)
            self.assertEqual(r.stdout, '', args)
            lines = r.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, r.stderr)
            self.assertIn(needle, lines[0])
        os.unlink(inside)


if __name__ == '__main__':
    unittest.main()
