"""check_network between two hosts: two network namespaces of the test's own joined by a
veth pair, the "robot" at 192.0.2.1 running a ROS master (roscore, with rosout) and the
"workstation" at 192.0.2.2 (documentation addresses, RFC 5737; no default route, nothing
leaves the namespaces). The right settings pass; each mistake people make fails with the
fix named: ROS_IP not this machine's, ROS_IP loopback, ROS_IP an address of this machine
the robot cannot reach (the case that leaves rviz silently empty), a master that does not
answer. Needs root (CI runs as root)."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'check_network')
ROBOT, WORKSTATION = '192.0.2.1', '192.0.2.2'
UNREACHABLE = '198.51.100.2'  # also the workstation's, on a network the robot has no route to


def ip(*args):
    subprocess.run(['ip'] + list(args), check=True, capture_output=True, text=True, timeout=10)


class CheckNetworkBetweenTwoHosts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        tag = str(os.getpid() % 100000)
        cls.robot_ns, cls.ws_ns = 'navR' + tag, 'navW' + tag
        cls.home = tempfile.mkdtemp(prefix='check_network_')
        ip('netns', 'add', cls.robot_ns)
        ip('netns', 'add', cls.ws_ns)
        ip('link', 'add', 'vR' + tag, 'type', 'veth', 'peer', 'name', 'vW' + tag)
        ip('link', 'set', 'vR' + tag, 'netns', cls.robot_ns)
        ip('link', 'set', 'vW' + tag, 'netns', cls.ws_ns)
        for ns, dev, addr in ((cls.robot_ns, 'vR' + tag, ROBOT), (cls.ws_ns, 'vW' + tag, WORKSTATION)):
            ip('-n', ns, 'addr', 'add', addr + '/24', 'dev', dev)
            ip('-n', ns, 'link', 'set', dev, 'up')
            ip('-n', ns, 'link', 'set', 'lo', 'up')
        ip('-n', cls.ws_ns, 'addr', 'add', UNREACHABLE + '/24', 'dev', 'lo')
        env = dict(os.environ, ROS_IP=ROBOT, ROS_MASTER_URI='http://%s:11311' % ROBOT, ROS_HOME=cls.home)
        cls.roscore = subprocess.Popen(['ip', 'netns', 'exec', cls.robot_ns, 'roscore', '-p', '11311'],
                                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # Up when the workstation's check of the right settings passes (rosout included).
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            if cls.check(ROS_IP=WORKSTATION).returncode == 0:
                break
            time.sleep(1.0)

    @classmethod
    def tearDownClass(cls):
        cls.roscore.send_signal(signal.SIGINT)  # roslaunch stops the master and rosout
        try:
            cls.roscore.wait(timeout=20)
        except subprocess.TimeoutExpired:
            cls.roscore.kill()
            cls.roscore.wait()
        for ns in (cls.robot_ns, cls.ws_ns):
            subprocess.run(['ip', 'netns', 'del', ns], capture_output=True)
        shutil.rmtree(cls.home, ignore_errors=True)

    @classmethod
    def check(cls, **settings):
        env = {k: v for k, v in os.environ.items() if k not in ('ROS_IP', 'ROS_HOSTNAME', 'ROS_MASTER_URI')}
        env.update(ROS_MASTER_URI='http://%s:11311' % ROBOT, ROS_HOME=cls.home)
        env.update(settings)
        return subprocess.run(['ip', 'netns', 'exec', cls.ws_ns, 'python3', SCRIPT, '--timeout', '3'],
                              env=env, capture_output=True, text=True, timeout=60)

    def test_the_right_settings_pass(self):
        r = self.check(ROS_IP=WORKSTATION)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn('rosout connected back to this machine at %s' % WORKSTATION, r.stdout)

    def test_a_ros_ip_that_is_not_this_machines(self):
        r = self.check(ROS_IP='192.0.2.99')
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn('ROS_IP=192.0.2.99 is not an address of this machine', r.stdout)
        self.assertIn('set ROS_IP=%s' % WORKSTATION, r.stdout)

    def test_loopback_with_the_master_elsewhere(self):
        r = self.check(ROS_IP='127.0.0.1')
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn('loopback', r.stdout)
        self.assertIn('set ROS_IP=%s' % WORKSTATION, r.stdout)

    def test_an_address_of_this_machine_the_robot_cannot_reach(self):
        # The master answers and registration works (this machine reaches the robot); only
        # the way back is broken: what leaves rviz empty without an error.
        r = self.check(ROS_IP=UNREACHABLE)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn('OK    the master at', r.stdout)
        self.assertIn('the robot did not connect back to this machine at %s' % UNREACHABLE, r.stdout)
        self.assertIn('set ROS_IP=%s' % WORKSTATION, r.stdout)

    def test_a_master_that_does_not_answer(self):
        r = self.check(ROS_IP=WORKSTATION, ROS_MASTER_URI='http://192.0.2.7:11311')
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn('does not answer', r.stdout)

    def test_no_master_uri(self):
        env_unset = self.check(ROS_IP=WORKSTATION, ROS_MASTER_URI='')
        self.assertEqual(env_unset.returncode, 1, env_unset.stdout)
        self.assertIn('ROS_MASTER_URI is not set', env_unset.stdout)


if __name__ == '__main__':
    unittest.main()
