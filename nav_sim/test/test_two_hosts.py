"""A robot and a remote workstation, two hosts in one test: two network namespaces of the
test's own joined by a veth pair, the "robot" at 192.0.2.1 and the "workstation" at
192.0.2.2 (documentation addresses, RFC 5737; no default route, nothing leaves them).

The robot runs the master and the whole stack on the simulator (nav_sim sim.launch, Fig. 9,
no route of its own: it waits for a goal), with ROS_IP its address. The workstation, with
ROS_MASTER_URI=http://192.0.2.1:11311 and ROS_IP its own address, first passes
nav_ros_util's check_network, then runs under Xvfb:
  - rviz with the shipped config (nav_sim/rviz/nav.rviz);
  - rosbag record of the run;
  - the goal sent as rviz's 2D Nav Goal tool sends it (workstation_goal.py).
Asserted: the robot stops within 2 cm of the goal; the screenshot shows the reflectors, the
plan and the robot where the top-down view projects them (pixel colours, the projection
from the view's scale and focal point in nav.rviz and the render area found by its grid);
the workstation's bag replayed through nav_kalman's localize_bag gives the live /pose
within 1 mm for at least 95 % of the poses. The screenshot is kept as
build/artifacts/nav_sim/rviz.png. Needs root (CI runs as root)."""
import json
import math
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.join(HERE, '..')
WORLD = os.path.join(PKG, '..', 'nav_world', 'worlds', 'fig9.yaml')
RVIZ = os.path.join(PKG, 'rviz', 'nav.rviz')
# build/artifacts/nav_sim, next to the devel space this test runs from.
_devel = os.environ.get('CMAKE_PREFIX_PATH', '/tmp').split(':')[0]
ARTIFACTS = os.path.join(os.path.dirname(_devel), 'artifacts', 'nav_sim')
os.makedirs(ARTIFACTS, exist_ok=True)
ROBOT, WORKSTATION = '192.0.2.1', '192.0.2.2'
MASTER = 'http://%s:11311' % ROBOT
SCREEN_W, SCREEN_H = 1280, 800
RECORDED = ['/joint_states', '/nav200/reflectors', '/nav200/pose', '/initialpose', '/pose', '/ground_truth',
            '/plan']


def ip(*args):
    subprocess.run(['ip'] + list(args), check=True, capture_output=True, text=True, timeout=10)


def read(path):
    with open(path) as f:
        return f.read()


def load_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f)


def read_ppm(path):
    """A binary PPM (P6, maxval 255): (width, height, bytes of RGB rows)."""
    with open(path, 'rb') as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            pos = data.index(b'\n', pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b'P6' or fields[3] != b'255':
        raise ValueError('%s: not an 8-bit binary PPM' % path)
    w, h = int(fields[1]), int(fields[2])
    return w, h, data[pos + 1:pos + 1 + 3 * w * h]


class Image:
    def __init__(self, path):
        self.w, self.h, self.rgb = read_ppm(path)

    def at(self, x, y):
        i = 3 * (y * self.w + x)
        return tuple(self.rgb[i:i + 3])

    def near(self, x, y, radius, predicate):
        """Whether a pixel within radius (px, a square) of (x, y) satisfies predicate."""
        for v in range(max(0, int(y) - radius), min(self.h, int(y) + radius + 1)):
            for u in range(max(0, int(x) - radius), min(self.w, int(x) + radius + 1)):
                if predicate(self.at(u, v)):
                    return True
        return False


def grid_like(c):
    # nav.rviz's grid, 160;160;164, as rviz blends its one-pixel lines into the white
    # background: 208;208;210 or 232;232;233 (measured), a touch of blue that the greys of
    # the Qt panels (239;239;239, 184;184;184, ...) do not have.
    return 200 <= c[0] <= 236 and c[1] == c[0] and 1 <= c[2] - c[0] <= 3


def render_area(img):
    """The render panel, (left, top, right, bottom) px: the grid's lines cross all of it
    (the grid, 12 m square about (3, 3), is larger than the view), so the rows and columns
    that are grid over most of their length bound it."""
    rows = [v for v in range(img.h) if sum(grid_like(img.at(u, v)) for u in range(0, img.w, 2)) > img.w // 6]
    cols = [u for u in range(img.w) if sum(grid_like(img.at(u, v)) for v in range(0, img.h, 2)) > img.h // 6]
    if not rows or not cols:
        raise AssertionError('no grid in the screenshot: the render area is not drawn')
    left = min(u for u in range(img.w) if any(grid_like(img.at(u, v)) for v in rows))
    right = max(u for u in range(img.w) if any(grid_like(img.at(u, v)) for v in rows))
    top = min(v for v in range(img.h) if any(grid_like(img.at(u, v)) for u in cols))
    bottom = max(v for v in range(img.h) if any(grid_like(img.at(u, v)) for u in cols))
    return left, top, right, bottom, cols


@unittest.skipIf(os.environ.get('NAV_TOOLING_ONCE'), 'rviz, rosbag and the network: the plain build checks them; '
                 'the Fig. 9 stack runs under the sanitizer in test_scenarios (scripts/sanitize.sh)')
class TwoHosts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        tag = str(os.getpid() % 100000)
        cls.robot_ns, cls.ws_ns = 'simR' + tag, 'simW' + tag
        cls.tmp = tempfile.mkdtemp(prefix='two_hosts_')
        ip('netns', 'add', cls.robot_ns)
        ip('netns', 'add', cls.ws_ns)
        ip('link', 'add', 'sR' + tag, 'type', 'veth', 'peer', 'name', 'sW' + tag)
        ip('link', 'set', 'sR' + tag, 'netns', cls.robot_ns)
        ip('link', 'set', 'sW' + tag, 'netns', cls.ws_ns)
        for ns, dev, addr in ((cls.robot_ns, 'sR' + tag, ROBOT), (cls.ws_ns, 'sW' + tag, WORKSTATION)):
            ip('-n', ns, 'addr', 'add', addr + '/24', 'dev', dev)
            ip('-n', ns, 'link', 'set', dev, 'up')
            ip('-n', ns, 'link', 'set', 'lo', 'up')

    @classmethod
    def tearDownClass(cls):
        for ns in (cls.robot_ns, cls.ws_ns):
            subprocess.run(['ip', 'netns', 'del', ns], capture_output=True)
        if not os.environ.get('KEEP_TWO_HOSTS'):
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def env(self, address, home):
        env = {k: v for k, v in os.environ.items() if k not in ('ROS_IP', 'ROS_HOSTNAME', 'ROS_MASTER_URI')}
        os.makedirs(os.path.join(self.tmp, home), exist_ok=True)
        env.update(ROS_IP=address, ROS_MASTER_URI=MASTER, ROS_HOME=os.path.join(self.tmp, home))
        return env

    def test_rviz_goal_and_bag_from_the_workstation(self):
        world = load_yaml(WORLD)
        goal = world['goal']
        log = open(os.path.join(self.tmp, 'robot.log'), 'w')
        # start_subscribers 2: the simulator's clock waits for the workstation's recorder.
        robot = subprocess.Popen(['ip', 'netns', 'exec', self.robot_ns, 'roslaunch', '-p', '11311', 'nav_sim',
                                  'sim.launch', 'world:=' + WORLD, 'route_from_world:=false',
                                  'start_subscribers:=2'],
                                 env=self.env(ROBOT, 'robot'), stdout=log, stderr=subprocess.STDOUT)
        ws_env = self.env(WORKSTATION, 'ws')
        bag = os.path.join(self.tmp, 'ws.bag')
        ppm = os.path.join(self.tmp, 'rviz.ppm')
        shot = os.path.join(ARTIFACTS, 'rviz.png')
        result = os.path.join(self.tmp, 'result.json')
        if os.path.exists(shot):
            os.remove(shot)
        try:
            deadline = time.monotonic() + 90
            while True:
                check = subprocess.run(['ip', 'netns', 'exec', self.ws_ns, 'rosrun', 'nav_ros_util', 'check_network',
                                        '--timeout', '3'], env=ws_env, capture_output=True, text=True, timeout=60)
                if check.returncode == 0:
                    break
                self.assertIsNone(robot.poll(), 'the robot side exited: see ' + log.name)
                self.assertLess(time.monotonic(), deadline, 'check_network never passed:\n' + check.stdout)
                time.sleep(1.0)
            script = ('rosrun rosbag record -O {bag} __name:=ws_record {topics} >/dev/null & rec=$!\n'
                      'rviz -d {rviz} >{tmp}/rviz.log 2>&1 & rviz=$!\n'
                      'python3 {goal_py} {x} {y} 150 >{result}; status=$?\n'
                      'sleep 2; import -window root -depth 8 {ppm}; import -window root {shot}\n'
                      'rosnode list >{tmp}/nodes.txt; rostopic info /plan >{tmp}/plan.txt\n'
                      'kill -INT $rec $rviz; wait $rec; wait $rviz; exit $status\n').format(
                bag=bag, topics=' '.join(RECORDED), rviz=RVIZ, tmp=self.tmp,
                goal_py=os.path.join(HERE, 'workstation_goal.py'), x=goal['x'], y=goal['y'], result=result,
                ppm=ppm, shot=shot)
            ws = subprocess.run(['ip', 'netns', 'exec', self.ws_ns, 'xvfb-run', '-a', '-s',
                                 '-screen 0 %dx%dx24' % (SCREEN_W, SCREEN_H), 'bash', '-c', script],
                                env=ws_env, capture_output=True, text=True, timeout=300)
        finally:
            robot.send_signal(signal.SIGINT)
            try:
                robot.wait(timeout=60)
            except subprocess.TimeoutExpired:
                robot.kill()
                robot.wait()
            log.close()
        self.assertEqual(ws.returncode, 0, 'workstation: ' + ws.stdout[-2000:] + ws.stderr[-2000:])

        # (b) The goal from the workstation, reached.
        with open(result) as f:
            out = json.load(f)
        miss = math.hypot(out['final'][0] - goal['x'], out['final'][1] - goal['y'])
        print('goal from the workstation: stopped %.1f mm from it, %.1f s after it was sent'
              % (1000 * miss, out['stopped_s'] - out['goal_sent_s']))
        self.assertLess(miss, 0.02)

        # (a) rviz on the workstation: joined the graph, subscribed to the plan, drew the scene.
        self.assertIn('/rviz', read(os.path.join(self.tmp, 'nodes.txt')))
        self.assertIn('/rviz', read(os.path.join(self.tmp, 'plan.txt')).split('Subscribers:')[-1])
        self.check_screenshot(Image(ppm), world, out['final'], self.last_plan(bag))

        # (c) The workstation's bag through localize_bag: the live /pose again.
        self.check_replay(bag)

    @staticmethod
    def last_plan(bag_path):
        plan = None
        with rosbag.Bag(bag_path) as bag:
            for _, msg, _ in bag.read_messages(topics=['/plan']):
                if msg.poses:
                    plan = [(p.pose.position.x, p.pose.position.y) for p in msg.poses]
        return plan

    def check_screenshot(self, img, world, robot_pose, plan):
        self.assertEqual((img.w, img.h), (SCREEN_W, SCREEN_H))
        view = load_yaml(RVIZ)['Visualization Manager']['Views']['Current']
        scale, fx, fy = float(view['Scale']), float(view['X']), float(view['Y'])
        left, top, right, bottom, grid_cols = render_area(img)
        cx, cy = (left + right + 1) / 2.0, (top + bottom + 1) / 2.0
        print('render area x %d..%d, y %d..%d' % (left, right, top, bottom))

        def project(x, y):
            return cx + scale * (x - fx), cy - scale * (y - fy)

        # The model itself: the grid's vertical lines fall where it puts x = -3 + 0.5 k.
        for u in grid_cols[:: max(1, len(grid_cols) // 6)]:
            x = fx + (u + 0.5 - cx) / scale
            self.assertLess(abs(x * 2 - round(x * 2)) * 0.5 * scale, 1.5, 'grid line at u=%d is not on 0.5 m' % u)

        def blue(c):  # the world's reflector markers
            return c[2] > 180 and c[0] < 80 and c[2] - c[1] > 60

        missing = [r['id'] for r in world['reflectors'] if not img.near(*project(r['x'], r['y']), 3, blue)]
        self.assertEqual(missing, [], 'reflectors not drawn where they are: %s' % missing)
        # ... and not drawn everywhere: 0.3 m inside the room from each, no reflector colour.
        room = world['room']
        mid = ((room['x_min'] + room['x_max']) / 2, (room['y_min'] + room['y_max']) / 2)
        for r in world['reflectors']:
            d = math.hypot(mid[0] - r['x'], mid[1] - r['y'])
            inside = (r['x'] + 0.3 * (mid[0] - r['x']) / d, r['y'] + 0.3 * (mid[1] - r['y']) / d)
            self.assertFalse(img.near(*project(*inside), 2, blue), 'reflector colour off the reflectors')

        def orange(c):  # the plan, 255;140;0
            return c[0] > 200 and 90 < c[1] < 190 and c[2] < 90

        self.assertIsNotNone(plan, 'no plan was recorded')
        samples = []
        for (x0, y0), (x1, y1) in zip(plan, plan[1:]):
            n = max(1, int(math.hypot(x1 - x0, y1 - y0) / 0.1))
            samples += [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n) for k in range(n)]
        drawn = sum(img.near(*project(x, y), 2, orange) for x, y in samples)
        print('plan: %d of %d points drawn' % (drawn, len(samples)))
        self.assertGreaterEqual(drawn, 0.8 * len(samples))

        # The robot model (nav_description's disc, radius from the world) at its final true
        # pose: its blue-grey (URDF grey 0.7;0.7;0.75 at alpha 0.8, measured 193;193;204) over
        # most of a ring at 0.4 and 0.7 of its radius, and not on a ring 0.3 m outside it.
        def robot_grey(c):
            return c[0] == c[1] and 8 <= c[2] - c[0] <= 14 and c[0] < 215

        rx, ry, _ = robot_pose
        radius = world['robot']['radius']

        def on_ring(rho):
            pixels = [project(rx + rho * math.cos(k * math.pi / 18), ry + rho * math.sin(k * math.pi / 18))
                      for k in range(36)]
            return sum(robot_grey(img.at(int(u), int(v))) for u, v in pixels) / 36.0

        inside = (on_ring(0.4 * radius) + on_ring(0.7 * radius)) / 2
        outside = on_ring(radius + 0.3)
        print('robot model: %.0f %% of the inner rings, %.0f %% of the outer one' % (100 * inside, 100 * outside))
        self.assertGreaterEqual(inside, 0.7)
        self.assertLessEqual(outside, 0.1)

    def check_replay(self, bag_path):
        out = bag_path + '.replay.bag'
        r = subprocess.run(['rosrun', 'nav_kalman', 'localize_bag', bag_path, out, '--world', WORLD],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        live = {}
        with rosbag.Bag(bag_path) as bag:
            for _, msg, _ in bag.read_messages(topics=['/pose']):
                live[msg.header.stamp.to_nsec()] = msg.pose.pose.position
        errors = []
        with rosbag.Bag(out) as bag:
            for _, msg, _ in bag.read_messages(topics=['/pose']):
                same = live.get(msg.header.stamp.to_nsec())
                if same is not None:
                    p = msg.pose.pose.position
                    errors.append(math.hypot(p.x - same.x, p.y - same.y))
        self.assertGreater(len(errors), 0.9 * len(live), 'the replay does not give the live stamps')
        within = sum(e <= 0.001 for e in errors) / float(len(errors))
        errors.sort()
        print('replay of the workstation bag: %d poses, %.1f %% within 1 mm of live, median %.3f mm, max %.3f mm'
              % (len(errors), 100 * within, 1000 * errors[len(errors) // 2], 1000 * errors[-1]))
        self.assertGreaterEqual(within, 0.95)


if __name__ == '__main__':
    unittest.main()
