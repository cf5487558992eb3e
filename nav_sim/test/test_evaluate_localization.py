"""The localization evaluation whose figures nav_kalman/README.md quotes, run in full in CI
(10 seeds x 300 s on the Fig. 7 world, realistic odometry: it takes about 10 s): the EKF's
mean RMS, worst max and mean heading RMS within 25 % of the README's figures, the recovery
from both Fig. 7 disturbances within the README's figures, triangulation alone and odometry
alone far worse (what the filter is for); the same in positioning mode, where issue 17's
targets (1.5 mm RMS, 5 mm max) hold too. A bad command line is refused."""
import os
import re
import subprocess
import unittest

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')
# nav_kalman/README.md, "Measured" (the same command).
README = {'rms_mm': 0.58, 'max_mm': 2.56, 'heading_deg': 0.056, 'tri_rms_mm': 11.7,
          'offset_recovery_s': 0.0, 'jump_recovery_s': 0.38}
# The same in positioning mode (--positioning: the NAV200's own poses, sigma 5 mm at 8 Hz).
POSITIONING = {'rms_mm': 1.27, 'max_mm': 4.27, 'heading_deg': 0.080, 'raw_rms_mm': 7.26,
               'offset_recovery_s': 0.0, 'jump_recovery_s': 0.25}


def evaluate(*args):
    return subprocess.run(['rosrun', 'nav_sim', 'evaluate_localization'] + list(args),
                          capture_output=True, text=True, timeout=600)


def number(pattern, text):
    m = re.search(pattern, text)
    assert m, 'no match for %r in:\n%s' % (pattern, text[-2000:])
    return float(m.group(1))


class EvaluateLocalization(unittest.TestCase):
    def test_the_readme_figures_on_10_seeds_of_300_s(self):
        r = evaluate('--world', os.path.join(WORLDS, 'fig7.yaml'), '--seeds', '10', '--duration', '300')
        self.assertEqual(r.returncode, 0, r.stderr)
        out = r.stdout
        print(out[-1200:])
        self.assertIn('left wheel radius +0.50 %, 2048 ticks per turn', out)  # realistic odometry
        self.assertLessEqual(number(r'EKF: mean RMS ([0-9.]+) mm', out), 1.25 * README['rms_mm'])
        self.assertLessEqual(number(r'worst max ([0-9.]+) mm', out), 1.25 * README['max_mm'])
        self.assertLessEqual(number(r'mean heading RMS ([0-9.]+) deg', out), 1.25 * README['heading_deg'])
        tri = number(r'triangulation alone: mean RMS ([0-9.]+) mm', out)
        self.assertGreater(tri, 5 * README['rms_mm'])
        self.assertLessEqual(tri, 1.25 * README['tri_rms_mm'])
        self.assertGreater(number(r'odometry alone: mean RMS ([0-9.]+) mm', out), 100.0)
        self.assertLessEqual(number(r'disturbance 0 at 100 s: worst recovery ([0-9.]+) s', out),
                             README['offset_recovery_s'] + 0.125)  # within one scan
        self.assertLessEqual(number(r'disturbance 1 at 200 s: worst recovery ([0-9.]+) s', out),
                             README['jump_recovery_s'] + 0.125)

    def test_positioning_mode_on_10_seeds_of_300_s(self):
        # Issue 17's reference: a positioning-mode NAV200 (robot.launch's default) in the Fig. 9
        # room at 0.45 m/s, its poses 7.1 mm RMS from the truth: robot_localization gave 1.9 mm
        # RMS / 5.2 mm max hand-tuned; the targets are 1.5 mm and 5 mm with the defaults.
        r = evaluate('--world', os.path.join(WORLDS, 'fig7.yaml'), '--seeds', '10', '--duration', '300',
                     '--positioning')
        self.assertEqual(r.returncode, 0, r.stderr)
        out = r.stdout
        print(out[-1200:])
        self.assertIn("positioning mode: the NAV200's own poses", out)
        rms = number(r'EKF: mean RMS ([0-9.]+) mm', out)
        self.assertLessEqual(rms, min(1.5, 1.25 * POSITIONING['rms_mm']))
        self.assertLessEqual(number(r'worst max ([0-9.]+) mm', out), min(5.0, 1.25 * POSITIONING['max_mm']))
        self.assertLessEqual(number(r'mean heading RMS ([0-9.]+) deg', out),
                             1.25 * POSITIONING['heading_deg'])
        raw = number(r'triangulation alone: mean RMS ([0-9.]+) mm', out)  # the poses alone
        self.assertGreater(raw, 4 * rms)
        self.assertLessEqual(raw, 1.25 * POSITIONING['raw_rms_mm'])
        self.assertLessEqual(number(r'disturbance 0 at 100 s: worst recovery ([0-9.]+) s', out),
                             POSITIONING['offset_recovery_s'] + 0.125)
        self.assertLessEqual(number(r'disturbance 1 at 200 s: worst recovery ([0-9.]+) s', out),
                             POSITIONING['jump_recovery_s'] + 0.125)

    def test_a_bad_command_line_is_refused(self):
        r = evaluate('--seeds')
        self.assertEqual(r.returncode, 2)
        self.assertIn('usage', r.stderr)


if __name__ == '__main__':
    unittest.main()
