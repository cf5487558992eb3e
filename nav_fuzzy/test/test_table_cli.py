"""`rosrun nav_fuzzy table --csv`: the controller's look-up table as CSV (no master)."""
import csv
import io
import math
import os
import subprocess
import tempfile
import unittest

FLL = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'fll', 'paper_controller.fll')


def table_binary():
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(':'):
        candidate = os.path.join(prefix, 'lib', 'nav_fuzzy', 'table')
        if os.path.isfile(candidate):
            return candidate
    raise RuntimeError('table binary not found in CMAKE_PREFIX_PATH')


def run(*args):
    return subprocess.run([table_binary()] + list(args), capture_output=True, text=True, timeout=120)


class TableCliTest(unittest.TestCase):
    def test_prints_the_whole_grid(self):
        r = run('--fll', FLL, '--cells', '4', '--csv')
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = list(csv.reader(io.StringIO(r.stdout)))
        self.assertEqual(rows[0], ['theta_e', 'd_g', 's_l', 's_r'])
        values = [[float(x) for x in row] for row in rows[1:]]
        thetas = sorted({v[0] for v in values})
        dists = sorted({v[1] for v in values})
        self.assertEqual(len(values), len(thetas) * len(dists))
        # FLL units: theta_E in deg over its range, D_G in m, outputs in [0, 1].
        self.assertAlmostEqual(thetas[0], -90.0)
        self.assertAlmostEqual(thetas[-1], 90.0)
        self.assertAlmostEqual(dists[0], 0.0)
        self.assertAlmostEqual(dists[-1], 1.0)
        for theta, dist, sl, sr in values:
            self.assertTrue(math.isfinite(sl) and math.isfinite(sr))
            self.assertTrue(0.0 <= sl <= 1.0 and 0.0 <= sr <= 1.0)
        by_key = {(round(v[0], 6), round(v[1], 6)): v for v in values}
        # Table 1, ZE/F: H H, equal wheels, the fastest cell.
        ze_f = by_key[(0.0, 1.0)]
        self.assertAlmostEqual(ze_f[2], ze_f[3], places=9)
        self.assertAlmostEqual(ze_f[2], max(max(v[2], v[3]) for v in values), places=9)
        # Mirror symmetry S_L(theta, D) = S_R(-theta, D).
        for (theta, dist), v in by_key.items():
            self.assertAlmostEqual(v[2], by_key[(round(-theta, 6) + 0.0, dist)][3], places=6)

    def test_bad_input(self):
        with tempfile.NamedTemporaryFile('w', suffix='.fll', delete=False) as f:
            f.write(open(FLL).read().replace('term: ZE Triangle', 'term: ZZ Triangle'))
            broken = f.name
        for args, code, needle in [
                (['--fll', broken, '--csv'], 1, 'theta_E must have exactly the terms'),
                (['--fll', '/nonexistent.fll', '--csv'], 1, 'FUZZY_BAD_FLL'),
                (['--cells', 'many', '--csv'], 2, '--cells'),
                (['--fll', FLL], 2, '--csv is required'),
                (['--bogus'], 2, 'unknown argument')]:
            r = run(*args)
            self.assertEqual(r.returncode, code, (args, r.stderr))
            self.assertEqual(r.stdout, '')
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            self.assertIn(needle, r.stderr)
        os.unlink(broken)


if __name__ == '__main__':
    unittest.main()
