"""rviz on a running simulation, under Xvfb: nav_sim/rviz/nav.rviz loads, rviz joins the
graph and subscribes to what it shows, and a screenshot is kept as an artifact
(build/artifacts/nav_sim/rviz.png)."""
import os
import signal
import socket
import subprocess
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.join(HERE, '..')
WORLD = os.path.join(PKG, '..', 'nav_world', 'worlds', 'fig9.yaml')
# build/artifacts/nav_sim, next to the devel space this test runs from.
_devel = os.environ.get('CMAKE_PREFIX_PATH', '/tmp').split(':')[0]
ARTIFACTS = os.path.join(os.path.dirname(_devel), 'artifacts', 'nav_sim')
os.makedirs(ARTIFACTS, exist_ok=True)


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


class RvizTest(unittest.TestCase):
    def test_rviz_shows_the_simulation(self):
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_IP='127.0.0.1')
        launch = subprocess.Popen(['roslaunch', '-p', str(port), 'nav_sim', 'sim.launch', 'world:=%s' % WORLD],
                                  env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        shot = os.path.join(ARTIFACTS, 'rviz.png')
        if os.path.exists(shot):
            os.remove(shot)
        script = ('rviz -d %s & pid=$!; sleep 20; import -window root %s; '
                  'rosnode list > %s/rviz_nodes.txt; rostopic info /plan > %s/rviz_plan.txt; kill -INT $pid; wait $pid'
                  % (os.path.join(PKG, 'rviz', 'nav.rviz'), shot, ARTIFACTS, ARTIFACTS))
        try:
            r = subprocess.run(['xvfb-run', '-a', '-s', '-screen 0 1280x800x24', 'bash', '-c', script],
                               env=env, capture_output=True, text=True, timeout=180)
        finally:
            launch.send_signal(signal.SIGINT)
            launch.wait(timeout=60)
        self.assertTrue(os.path.exists(shot), r.stderr[-2000:])
        self.assertGreater(os.path.getsize(shot), 20000)  # not a blank screen
        nodes = open(os.path.join(ARTIFACTS, 'rviz_nodes.txt')).read()
        self.assertIn('/rviz', nodes)
        self.assertIn('/nav_manager', nodes)
        # rviz subscribed to the plan it draws.
        self.assertIn('/rviz', open(os.path.join(ARTIFACTS, 'rviz_plan.txt')).read().split('Subscribers:')[-1])


if __name__ == '__main__':
    unittest.main()
