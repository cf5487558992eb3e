"""The paper's scenarios end to end: run_scenario (a real master, every nodelet) on the
Fig. 8 and Fig. 9 worlds, with the thresholds of ../shared/SPEC.md."""
import json
import os
import subprocess
import tempfile
import unittest

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')


def run_scenario(world, out):
    r = subprocess.run(['rosrun', 'nav_sim', 'run_scenario', '--world', os.path.join(WORLDS, world),
                        '--out', out], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr + open(os.path.join(out, 'roslaunch.log')).read()[-3000:]
    with open(os.path.join(out, 'metrics.json')) as f:
        return json.load(f)


class ScenarioTest(unittest.TestCase):
    def check(self, m, out):
        self.assertTrue(m['reached'], m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        self.assertLessEqual(m['loc_max_m'], 0.02, m)
        for name in ('occupancy.png', 'path.png', 'localization_error.png'):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000, name)

    def test_fig8_route_without_obstacles(self):
        out = tempfile.mkdtemp(prefix='fig8_')
        m = run_scenario('fig8.yaml', out)
        self.check(m, out)

    def test_fig9_two_obstacles_found_on_the_way(self):
        out = tempfile.mkdtemp(prefix='fig9_')
        m = run_scenario('fig9.yaml', out)
        self.check(m, out)
        self.assertGreaterEqual(m['min_clearance_m'], 0.0, m)  # never touches a collision circle
        self.assertGreaterEqual(m['replans'], 2, m)  # the near obstacle, then the second


if __name__ == '__main__':
    unittest.main()
