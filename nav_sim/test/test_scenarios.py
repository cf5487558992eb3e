"""The paper's scenarios end to end: run_scenario (a real master, every nodelet) on the
Fig. 8 and Fig. 9 worlds and a room of 24 obstacles, with the thresholds of
../shared/SPEC.md. The obstacles are unknown until nav_tangent's detector finds them in
the simulated /scan and /sonar (the simulator's oracle is off)."""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')


def run_scenario(world, out, *extra):
    r = subprocess.run(['rosrun', 'nav_sim', 'run_scenario', '--world', os.path.join(WORLDS, world),
                        '--out', out] + list(extra), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr + open(os.path.join(out, 'roslaunch.log')).read()[-3000:]
    with open(os.path.join(out, 'metrics.json')) as f:
        return json.load(f)


# Every run's output folder lives under one scratch folder, removed at the end unless
# NAV_KEEP_TEST_OUTPUT is set (the metrics of a failed run are in its assertion message).
SCRATCH = None


def scratch(prefix):
    global SCRATCH
    if SCRATCH is None:
        SCRATCH = tempfile.mkdtemp(prefix='test_scenarios_')
    return tempfile.mkdtemp(prefix=prefix, dir=SCRATCH)


def tearDownModule():
    if SCRATCH and not os.environ.get('NAV_KEEP_TEST_OUTPUT'):
        shutil.rmtree(SCRATCH, ignore_errors=True)


# Seeds 1-3 (NAV_SCENARIO_SEEDS: how many; scripts/sanitize.sh runs 1 under ASan).
SEEDS = tuple(range(1, int(os.environ.get('NAV_SCENARIO_SEEDS', '3')) + 1))


# The localization level each run must hold, mm (RMS, max after the first 2 s), besides
# SPEC's 3 mm / 1 cm. With the wheel scales in the filter's state (2026-12-22) one run of
# each of seeds 1-3 gave at worst Fig. 8 0.74 / 1.86, Fig. 9 0.79 / 1.63, the room 0.93 /
# 2.45 mm; run to run the figures have moved by up to 2x on one seed (thread timing
# decides which scan an odometry step meets), so the level is twice the worst, and never
# looser than the level before the scales (Fig. 8 1.75 / 3.2, Fig. 9 1.8 / 3.9, the room
# 3.0 / 6.3, set from six runs: the room's RMS then reached 3.06 mm in a CI run, over SPEC).
# The root README quotes these bounds beside its one-run table.
LEVEL_MM = {'fig8': (1.5, 3.2), 'fig9': (1.6, 3.3), 'room': (1.9, 4.9)}


class ScenarioTest(unittest.TestCase):
    def check(self, m, out, world, tracking=True, level=None):
        self.assertTrue(m['reached'], m)
        # The monitor got every plan (by their header.seq): the replans and the time ratio
        # measure the run (a CI run at 23b676c counted 0 replans from the last plan alone).
        self.assertEqual(m['plans_missed'], 0, m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        self.check_localization(m)
        if level:
            rms_mm, max_mm = LEVEL_MM[level]
            self.assertLessEqual(m['loc_rms_m'], 1e-3 * rms_mm, (level, m))
            self.assertLessEqual(m['loc_max_m'], 1e-3 * max_mm, (level, m))
        if tracking:
            self.check_tracking(m)
        self.check_wheel_commands(m, world)
        for name in ('occupancy.png', 'path.png', 'localization_error.png'):
            self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000, name)

    def check_localization(self, m):
        # SPEC's targets, through the nodelets with realistic odometry: RMS <= 3 mm, max <= 1
        # cm, heading RMS <= 0.2 deg (after the first 2 s). Measured on seeds 1-3: Fig. 9
        # 0.68-0.79 mm, max 1.43-1.63 mm, 0.048-0.060 deg; the room 0.80-0.93 mm, max
        # 1.84-2.45 mm, 0.056-0.057 deg (LEVEL_MM above).
        self.assertLessEqual(m['loc_rms_m'], 0.003, m)
        self.assertLessEqual(m['loc_max_m'], 0.01, m)
        self.assertLessEqual(m['heading_rms_deg'], 0.2, m)

    def check_tracking(self, m):
        # The default controller (track): never more than 2 cm from the plan in force
        # (outside the first 2 s and the 2 s after a disturbance, while the estimate it
        # steers by settles), and within 10 % of the minimum time the wheels allow on the
        # executed plan. Measured at 4abb0ba on seeds 1-5: Fig. 8 2.9-6.2 mm, x1.032-1.049; Fig. 9
        # 1.6-2.3 mm (10.7-15.3 mm with the first 2 s), x1.019-1.023; the room 1.7-2.6 mm
        # (10.4-19.6 mm with the first 2 s), x1.013-1.016; Fig. 7 (seed 1) 6.0 mm, x1.037. At
        # 829d6e1 (no creep after a corner, the progress put back after a jump along the
        # plan): Fig. 8 (seed 1) 2.9 mm, x1.015; Fig. 7 seeds 1-5 2.4-2.8 mm, x1.023-1.029
        # (before, 0.24 m on four of them once the robot was faster: nav_fuzzy's README).
        # SPEC's 2 cm; the time at the README's level: "within 2 to 5 %" of the limit, +2
        # points (the target was 1.10).
        self.assertLessEqual(m['cross_track_max_undisturbed_m'], 0.02, m)
        self.assertLessEqual(m['time_ratio_to_limit'], 1.07, m)

    def check_wheel_commands(self, m, world):
        """No wheel command beyond the world's limits: speed max_wheel_speed, and
        acceleration max_wheel_accel between consecutive commands (their stamps; the
        controller limits each step by the same, in both modes). Measured on seed 1 of
        every scenario here: 0.5 m/s and 1.0 m/s^2 exactly, at the limits, never over."""
        import yaml
        with open(os.path.join(WORLDS, world)) as f:
            robot = yaml.safe_load(f)['robot']
        self.assertGreater(m['wheel_commands'], 100, m)
        self.assertLessEqual(m['wheel_speed_max_mps'], robot['max_wheel_speed'] + 1e-9, m)
        self.assertLessEqual(m['wheel_accel_max_mps2'], robot['max_wheel_accel'] * (1 + 1e-6), m)

    def test_fig8_route_without_obstacles(self):
        for seed in SEEDS:
            with self.subTest(seed=seed):
                out = scratch('fig8_s%d_' % seed)
                m = run_scenario('fig8.yaml', out, '--seed', str(seed))
                self.check(m, out, 'fig8.yaml', level='fig8')
                self.assertLessEqual(m['cross_track_max_m'], 0.02, m)  # no disturbance here

    def test_fig8_paper_controller(self):
        # The paper's controller alone (mode paper) still reaches the goal; it rounds
        # waypoint 2 in a loop of about 0.75 m (cross-track, not asserted: that is what
        # the track mode is for) and takes about 1.5 times the limit.
        out = scratch('fig8_paper_')
        m = run_scenario('fig8.yaml', out, '--controller', 'paper')
        self.assertTrue(m['reached'], m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        self.assertGreater(m['cross_track_max_m'], 0.1, m)  # the loop is there: the mode switched
        self.check_wheel_commands(m, 'fig8.yaml')  # its corrections go through the same limits

    def check_detection(self, m, count, max_error_m):
        self.assertGreaterEqual(m['min_clearance_m'], 0.0, m)  # never touches a collision circle
        self.assertEqual(m['obstacles_detected'], count, m)
        self.assertEqual(m['false_detections'], 0, m)  # over the whole run, duplicates too
        self.assertLessEqual(m['detection_center_error_mean_m'], 0.01, m)
        self.assertLessEqual(m['detection_center_error_max_m'], max_error_m, m)
        self.assertLessEqual(m['detection_radius_error_max_m'], max_error_m, m)
        # What the plan relies on: each true obstacle inside its estimate grown by the
        # planner's clearance margin (nav_tangent/config/planner.yaml, 3 cm), i.e. centre
        # error minus radius excess <= 3 cm (measured up to 1.8 cm on 34 runs).
        for d in m['detections']:
            if d['detected']:
                self.assertLessEqual(d['center_error_m'] - d['radius_error_m'], 0.03, d)

    def test_fig9_two_obstacles_found_on_the_way(self):
        for seed in SEEDS:
            with self.subTest(seed=seed):
                out = scratch('fig9_s%d_' % seed)
                m = run_scenario('fig9.yaml', out, '--seed', str(seed))
                self.check(m, out, 'fig9.yaml', level='fig9')
                self.check_detection(m, 2, 0.02)
                self.assertGreaterEqual(m['replans'], 2, m)  # the near obstacle, then the second
                near, far = m['detections'][1], m['detections'][0]  # obstacle 1 is the near one
                self.assertLess(near['detected_s'], far['detected_s'], m)

    def test_fig9_paper_method_whole_stack(self):
        # The paper's planner (--method paper) in the whole stack: the obstacles found on the
        # way, the route round them by corners (eq. 6-11) instead of arcs. The driven path is
        # collision-free, so never shorter than the exact plan with every obstacle known
        # (plan CLI); the corners make it longer (measured on seed 1: 3.98 and 4.04 m against
        # 3.56 m). Tracking is not asserted: a replan that starts at a kink to the robot's
        # heading (issue 18) gave 0.8 mm on one run and 113 mm on the next.
        out = scratch('fig9_paper_')
        m = run_scenario('fig9.yaml', out, '--method', 'paper')
        self.check(m, out, 'fig9.yaml', tracking=False)
        self.check_detection(m, 2, 0.02)
        r = subprocess.run(['rosrun', 'nav_tangent', 'plan', '--world', os.path.join(WORLDS, 'fig9.yaml')],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)
        exact = json.loads(r.stdout)['length']
        self.assertGreaterEqual(m['path_length_m'], exact + 0.2, m)

    def test_fig9_recorded_run_replays(self):
        # The localizer's replay, on a run without the laser (the simulator's oracle
        # reports the obstacles): 75 scans a second more on the one worker thread reorder
        # more arrivals against the recorder, under AddressSanitizer beyond the 2 mm
        # bound below (measured 2.2 mm, 73 % bit for bit), which is about the recording,
        # not about localization.
        out = scratch('fig9_rec_')
        m = run_scenario('fig9.yaml', out, '--record', '--arg', 'obstacles:=oracle')
        # Tracking is not this test's claim: with the oracle the obstacles come at first
        # sight and a replan can start at a kink to the robot's heading (the replanner
        # plans from the position only), which the robot rounds at speed: 19 to 51 mm on
        # 3 seeds (issue 18's note; the planner's to fix).
        self.check(m, out, 'fig9.yaml', tracking=False)
        self.assertGreaterEqual(m['min_clearance_m'], 0.0, m)
        self.check_replay(out)

    def test_fig7_disturbances_several_seeds(self):
        # The long run with the Fig. 7 disturbances (a 0.5 s NAV200 offset at 100 s, a
        # 0.3 m / 10 deg pose jump at 200 s) on NAV_FIG7_SEEDS seeds (default 5;
        # scripts/sanitize.sh runs 2 under AddressSanitizer): the run that once crashed
        # the nodelet manager at the jump (nav_tangent's replanner_test has the cause).
        seeds = int(os.environ.get('NAV_FIG7_SEEDS', '5'))
        for seed in range(1, seeds + 1):
            with self.subTest(seed=seed):
                out = scratch('fig7_s%d_' % seed)
                m = run_scenario('fig7.yaml', out, '--seed', str(seed))
                self.assertTrue(m['reached'], m)
                self.assertLessEqual(m['final_position_error_m'], 0.02, m)
                self.assertEqual(len(m['recovery_s']), 2, m)
                self.check_tracking(m)
                self.check_wheel_commands(m, 'fig7.yaml')  # the jump too: no step command
                # Back within the paper's 2 s after each: on 16 runs 0 s (offset) and 0.38
                # or 0.50 s (jump), but one clean-clone run on a loaded machine followed
                # the 0.5 s NAV200 offset (error 0.31 m, back after 1.74 s); the 0.5 s the
                # README quotes is the localizer's own evaluation (test_evaluate_localization.py).
                for t in m['recovery_s']:
                    self.assertLessEqual(t, 2.0, m)

    def test_random_routes_with_obstacles_found_on_the_way(self):
        # Issue 18's targets on NAV_RANDOM_ROUTES random routes (default 10; scripts/
        # sanitize.sh runs 1 under AddressSanitizer) in the 12 x 8 m room, six obstacles
        # unknown until sensed, three in the way: random_routes judges each route (reached,
        # goal within 2 cm, cross-track <= 2 cm outside the first 2 s, <= 1.10 x the limit,
        # no contact, wheel commands within the limits) and exits 2 naming a route that
        # misses one. Measured at 829d6e1 (10 routes, 81 s): final 3.1-5.3 mm, cross-track
        # 1.8-11.6 mm, 0.989-1.013 x the limit, clearance >= 2.1 cm.
        count = int(os.environ.get('NAV_RANDOM_ROUTES', '10'))
        out = scratch('random_routes_')
        r = subprocess.run(['rosrun', 'nav_sim', 'random_routes', '--out', out, '--count', str(count)],
                           capture_output=True, text=True, timeout=1800)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr[-3000:])
        with open(os.path.join(out, 'summary.json')) as f:
            summary = json.load(f)
        self.assertEqual(len(summary['routes']), count, summary)
        for route in summary['routes']:
            with self.subTest(route=route['route']):
                self.assertEqual(route['failed'], [], route)
                self.assertTrue(route['reached'], route)
                self.assertLessEqual(route['final_position_error_m'], 0.02, route)
                self.assertLessEqual(route['cross_track_max_undisturbed_m'], 0.02, route)
                self.assertLessEqual(route['time_ratio_to_limit'], 1.10, route)
                self.assertGreaterEqual(route['min_clearance_m'], 0.0, route)

    def test_fig9_kidnap_found_again_without_claiming_a_wrong_pose(self):
        # Issue 19's kidnap target through the nodelets, unlabelled reflectors: a correct
        # pose within 2 s (measured 0.38 s on seeds 1-3), and never a pose over 10 cm off
        # published with a 3 sigma under 10 cm, but for the instants before the first whole
        # scan after the lift has seen it (measured 0.12 s: at most two 8 Hz scans); the
        # robot still reaches the goal from where it was set down, without touching a
        # collision circle. Until the planner replanned on a pose that jumps off the plan
        # (PlannerRos, kJumpReplanM), the robot drove back to rejoin its old plan along a
        # way nothing had checked, through the first obstacle's circle: contact on seeds
        # 1-3 (-14.1, -15.5, -16.2 cm); now +2.5 to +2.6 cm, replanned 1.21-1.30 m off.
        # nav_world/worlds/fig9_kidnap.yaml: lifted 1.3 m and turned 90 deg 3 s into the
        # route; seed 1.
        m = run_scenario('fig9_kidnap.yaml', scratch('fig9_kidnap_'))
        self.assertTrue(m['reached'], m)
        self.assertLessEqual(m['final_position_error_m'], 0.02, m)
        self.assertEqual(len(m['recovery_s']), 1, m)
        self.assertLessEqual(m['recovery_s'][0], 2.0, m)
        self.assertLessEqual(m['overconfident_max_s'], 0.25, m)
        self.assertGreaterEqual(m['min_clearance_m'], 0.0, m)

    def test_room_of_24_obstacles_found_on_the_way(self):
        # Every obstacle is found: the route passes near most of them, the scanner sees
        # the rest across the room. Those seen only from 4 m or more (a few beams, one
        # side) are the worst fits: a short arc cannot tell a bigger circle further away
        # from the true one, so centre and radius err together. Before the detector
        # averaged the hits between its kept views (merge_distance_m), obstacle index 10
        # came out 3.55 cm off in an ASan CI run and 4.2 cm in a fresh-clone main job;
        # since, seeds 1-20 gave 7.3 to 18.1 mm at worst (9.8 to 29.4 mm without), the mean
        # 3.4 to 5.3 mm. The 3.5 cm bound is the README's claim, now met with 2x margin.
        for seed in SEEDS:
            with self.subTest(seed=seed):
                out = scratch('room_s%d_' % seed)
                m = run_scenario('large_room.yaml', out, '--seed', str(seed))
                self.check(m, out, 'large_room.yaml', level='room')
                self.check_detection(m, 24, 0.035)
                self.assertGreaterEqual(m['replans'], 1, m)

    def check_replay(self, out):
        """The recorded run through localize_bag: twice the same poses, bit for bit, and
        the same poses as the live localizer (up to the arrival order of the first
        messages, which only moves the start of the filter); the same with the shipped
        config given, which is the default; a robot's --param nav200_pose_mode:=always
        moves them a little; a bad value fails, naming the key."""
        import rosbag  # Debian's python3-rosbag, on the devel space's PYTHONPATH
        world = os.path.join(WORLDS, 'fig9.yaml')
        shipped = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_kalman',
                               'config', 'localizer.yaml')

        def localize_bag(name, *extra):
            path = os.path.join(out, name)
            r = subprocess.run(['rosrun', 'nav_kalman', 'localize_bag', os.path.join(out, 'run.bag'), path,
                                '--world', world] + list(extra), capture_output=True, text=True, timeout=300)
            if r.returncode != 0:
                return r, None
            with rosbag.Bag(path) as bag:
                return r, [(m.header.stamp.to_nsec(), m.pose.pose.position.x, m.pose.pose.position.y,
                            m.pose.pose.orientation.z, m.pose.pose.orientation.w)
                           for _, m, _ in bag.read_messages(topics=['/pose'])]

        replays = []
        for name in ('replay1.bag', 'replay2.bag'):
            r, poses = localize_bag(name)
            self.assertEqual(r.returncode, 0, r.stderr)
            replays.append(poses)
        self.assertGreater(len(replays[0]), 500)
        self.assertEqual(replays[0], replays[1])
        # The default is the shipped config/localizer.yaml, which localizer.launch loaded.
        r, poses = localize_bag('replay_config.bag', '--config', shipped)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(poses, replays[0])
        # A robot's parameter: the simulator's positioning-mode /nav200/pose (recorded, unused
        # by the live run's nav200_pose_mode never) now goes in: it initialises the filter
        # when recorded ahead of the first scan (not always: both come at the same instant),
        # and moves the poses a little (measured after 2 s: 0.65-0.93 mm at most, 0.26-0.32 mm
        # on average; the reflectors carry most of the information).
        r, poses = localize_bag('replay_always.bag', '--config', shipped, '--param', 'nav200_pose_mode:=always')
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLessEqual(poses[0][0], replays[0][0][0])
        always = {p[0]: p for p in poses}
        moved = [((always[t][1] - x) ** 2 + (always[t][2] - y) ** 2) ** 0.5
                 for t, x, y, _, _ in replays[0] if t >= 2e9]
        self.assertGreater(max(moved), 0.0)
        self.assertLess(max(moved), 0.005)
        r, _ = localize_bag('replay_bad.bag', '--param', 'nav200_pose_mode:=sometimes')
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("parameter nav200_pose_mode = 'sometimes' is not one of the allowed values", r.stderr)
        with rosbag.Bag(os.path.join(out, 'run.bag')) as bag:
            live = {m.header.stamp.to_nsec(): (m.pose.pose.position.x, m.pose.pose.position.y)
                    for _, m, _ in bag.read_messages(topics=['/pose'])}
        settled = [p for p in replays[0] if p[0] >= 2e9]  # after 2 s of settling
        diffs = [((x - live[t][0]) ** 2 + (y - live[t][1]) ** 2) ** 0.5 for t, x, y, _, _ in settled if t in live]
        # Every replayed pose has its live one (the recorder keeps up at 4x real time); the
        # share is not of all the poses, whose first 2 s are a fifth of a 10 s run.
        self.assertGreaterEqual(len(diffs), 0.98 * len(settled))
        # The live node publishes each pose with what it has at that instant; when a scan
        # reaches it after the next odometry messages (the recorder may have them the other
        # way round), those live poses lack the scan's last observations and differ by a
        # fraction of a millimetre; the next ones agree again. Measured: 81 % to 99 % of the
        # poses bit for bit, the others within 1.0 mm after the first 2 s (2.1 mm before).
        self.assertLess(max(diffs), 0.002)
        identical = sum(1 for t, x, y, _, _ in replays[0] if t in live and live[t] == (x, y))
        # Under ASan (scripts/sanitize.sh, NAV_TOOLING_ONCE) the instrumented live localizer
        # meets more scans after their odometry: a CI run at 18203b2 had 71 % bit for bit
        # (838 of 1175 poses; the 2 mm bound above held). As with test_replay_run's
        # tolerances, the share is the plain build's to check; that stage checks memory.
        if not os.environ.get('NAV_TOOLING_ONCE'):
            self.assertGreater(identical, 0.75 * len(replays[0]))


if __name__ == '__main__':
    unittest.main()
