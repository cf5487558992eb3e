"""run_scenario's own promises (SPEC, command-line tools): it exits non-zero, naming the
process, within 5 s of any process of the run dying; a run that ends without reaching the
goal exits 2 and says why; progress lines while it runs."""
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

WORLDS = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'nav_world', 'worlds')


def children(pid):
    """Direct children of a process, from /proc."""
    out = []
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                fields = f.read().rsplit(')', 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(entry))
    return out


def descendants(pid):
    """Every process under pid, at this instant."""
    out, todo = [], [pid]
    while todo:
        for child in children(todo.pop()):
            out.append(child)
            todo.append(child)
    return out


def alive(pid):
    """Running (a zombie, waiting for its parent to reap it, is gone as far as we care)."""
    try:
        with open('/proc/%d/stat' % pid) as f:
            return f.read().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def cmdline(pid):
    try:
        with open('/proc/%d/cmdline' % pid, 'rb') as f:
            return f.read().replace(b'\0', b' ').decode(errors='replace')
    except OSError:
        return ''


def start(world, out, *extra):
    return subprocess.Popen(['rosrun', 'nav_sim', 'run_scenario', '--world', os.path.join(WORLDS, world),
                             '--out', out, '--progress-period', '1'] + list(extra),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def manager_of(run):
    """The nodelet manager of this run (run_scenario -> roslaunch -> manager), not one of
    another test running beside it."""
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        for launch in children(run.pid):
            for child in children(launch):
                for pid in [child] + children(child):  # rosrun may put a shell between
                    if '__name:=nav_manager' in cmdline(pid) and ' manager ' in cmdline(pid) + ' ':
                        return pid
        time.sleep(0.2)
    raise AssertionError('no nodelet manager under run_scenario (pid %d)' % run.pid)


def wait_for_sim_time(out, t_s, timeout_s=120):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            with open(os.path.join(out, 'progress.json')) as f:
                if json.load(f)['t_s'] >= t_s:
                    return
        except (OSError, ValueError):
            pass
        time.sleep(0.1)
    raise AssertionError('the run did not reach %g s of sim time' % t_s)


class RunScenarioTest(unittest.TestCase):
    def test_a_killed_manager_ends_the_run_within_5_s_naming_it(self):
        out = tempfile.mkdtemp(prefix='kill_')
        self.addCleanup(shutil.rmtree, out, True)
        run = start('fig9.yaml', out, '--real-time-factor', '1')  # 10 s: time to kill it
        try:
            manager = manager_of(run)
            wait_for_sim_time(out, 2.0)  # the robot is on its way
            os.kill(manager, signal.SIGKILL)
            killed = time.monotonic()
            _, err = run.communicate(timeout=30)
            took = time.monotonic() - killed
        finally:
            if run.poll() is None:
                run.kill()
        self.assertEqual(run.returncode, 1, err)
        self.assertLess(took, 5.0, err)
        self.assertIn('SCENARIO_PROCESS_DIED: nav_manager killed by SIGKILL (exit code -9)', err)
        self.assertIn('last output of nav_manager', err)
        self.assertIn('sim ', err)  # progress lines came before
        with open(os.path.join(out, 'status.json')) as f:
            status = json.load(f)
        self.assertFalse(status['ok'])
        self.assertIn('nav_manager', status['reason'])
        self.assertFalse(os.path.exists(os.path.join(out, 'metrics.json')))

    def test_a_run_out_of_time_exits_2_saying_why(self):
        out = tempfile.mkdtemp(prefix='short_')
        self.addCleanup(shutil.rmtree, out, True)
        run = start('fig8.yaml', out, '--timeout', '6')
        metrics, err = run.communicate(timeout=300)
        self.assertEqual(run.returncode, 2, err)
        self.assertIn('SCENARIO_NOT_REACHED: fig8: time limit: 6 s of sim time', err)
        m = json.loads(metrics)
        self.assertFalse(m['reached'])
        self.assertTrue(m['end_reason'].startswith('time limit'), m['end_reason'])
        with open(os.path.join(out, 'status.json')) as f:
            status = json.load(f)
        self.assertEqual((status['ok'], status['reached']), (True, False))


class RunScenarioCleanupTest(unittest.TestCase):
    def test_sigterm_stops_the_run_and_leaves_nothing_behind(self):
        # A test's timeout or a supervisor stops run_scenario with SIGTERM: roslaunch and
        # everything it started (master, rosout, the manager, the monitor) must be gone
        # when it has exited, as after Ctrl-C; roslaunch runs in a session of its own, so
        # nothing else would stop them (found: a master, rosout and a rosbag recorder
        # alive an hour after a failed run).
        out = tempfile.mkdtemp(prefix='term_')
        self.addCleanup(shutil.rmtree, out, True)
        run = start('fig9.yaml', out, '--real-time-factor', '1')
        manager_of(run)  # the stack is up
        wait_for_sim_time(out, 1.0)
        started = descendants(run.pid)
        self.assertGreater(len(started), 5, [cmdline(p) for p in started])
        run.send_signal(signal.SIGTERM)
        _, err = run.communicate(timeout=40)
        self.assertEqual(run.returncode, 1, err)
        self.assertIn('SCENARIO_INTERRUPTED', err)
        deadline = time.monotonic() + 5  # the kernel reaps the orphans' exits
        while time.monotonic() < deadline and any(alive(p) for p in started):
            time.sleep(0.1)
        self.assertEqual([cmdline(p) for p in started if alive(p)], [])


if __name__ == '__main__':
    unittest.main()
