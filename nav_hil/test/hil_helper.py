#!/usr/bin/env python3
"""Runs inside a private network namespace (test_hil.py starts it with `unshare -n`), so
that LCM's UDP multicast between the processes never leaves this test:

  hil_helper.py watchdog OUT   bridge + emulator; the bridge's process is killed (SIGKILL)
                               while the wheels turn; when did the emulator brake?
  hil_helper.py route OUT      Fig. 8 through the real bridge with 30 % packet loss each
                               way, the link logged with lcm-logger; then the log replayed
                               into a listen-only bridge (file:// URL): same /odom?

Writes OUT/result.json with the measurements; test_hil.py asserts on them."""
import json
import math
import os
import re
import signal
import socket
import struct
import subprocess
import sys
import time

URL = 'udpm://239.255.76.67:7667?ttl=0'
HERE = os.path.dirname(os.path.abspath(__file__))
WORLD = os.path.join(HERE, '..', '..', 'nav_world', 'worlds', 'fig8.yaml')
WHEEL_RADIUS = 0.075
TICKS_PER_REV = 2048
STOP_WINDOW_S = 0.05  # speed window of the watchdog test: one tick in it is 4.6 mm/s


def network_up():
    subprocess.check_call(['ip', 'link', 'set', 'lo', 'up'])
    subprocess.check_call(['ip', 'route', 'add', '224.0.0.0/4', 'dev', 'lo'])


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def ros_env(port):
    env = dict(os.environ)
    env['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % port
    env['ROS_IP'] = '127.0.0.1'
    return env


def stop(proc, sig=signal.SIGINT, timeout=20):
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def read_lcm_log(path):
    """(utime, channel, data) of every event of an LCM event log (big-endian: sync word,
    event number, timestamp, channel length, data length, channel, data)."""
    events = []
    with open(path, 'rb') as f:
        blob = f.read()
    pos = 0
    while pos + 28 <= len(blob):
        sync, _, utime, clen, dlen = struct.unpack_from('>IqqII', blob, pos)
        if sync != 0xEDA1DA01:
            raise ValueError('bad sync word at byte %d' % pos)
        pos += 28
        channel = blob[pos:pos + clen].decode()
        pos += clen
        events.append((utime, channel, blob[pos:pos + dlen]))
        pos += dlen
    return events


def mcu_clock_offset(events):
    """The microcontroller stamps from its own clock (from 0 at its start): the PC time of
    its stamp 0, from the logger's receive times. The quickest packet has the least delay;
    its drift (100 ppm in the emulator) is 1.4 ms over a 14 s test."""
    return min(t * 1e-6 - struct.unpack_from('>q', data, 8)[0] * 1e-6
               for t, channel, data in events if channel == 'NAV_ENCODERS' and len(data) == 28)


def encoder_samples(events, offset=0.0):
    """(t, left ticks, right ticks) of NAV_ENCODERS packets: hash, utime, seq, left, right;
    t is the device's stamp plus `offset`."""
    out = []
    for _, channel, data in events:
        if channel == 'NAV_ENCODERS' and len(data) == 28:
            _, utime, _, left, right = struct.unpack('>qqiii', data)
            out.append((utime * 1e-6 + offset, left, right))
    return out


def status_samples(events, offset=0.0):
    """(t, watchdog_tripped, last_seq) of NAV_MCU_STATUS packets, t as in encoder_samples."""
    out = []
    for _, channel, data in events:
        if channel == 'NAV_MCU_STATUS' and len(data) == 37:
            _, utime, last_seq, tripped, _, _, _, _ = struct.unpack('>qqibifii', data)
            out.append((utime * 1e-6 + offset, tripped, last_seq))
    return out


def rim_speeds(samples, window_s):
    """(t, left m/s, right m/s): each encoder sample against the latest one at least
    window_s before it. One tick (0.23 mm) in a 10 ms packet period reads as 23 mm/s, so a
    threshold of a few mm/s needs a window that resolves it (0.05 s: 4.6 mm/s a tick)."""
    k = 2 * math.pi * WHEEL_RADIUS / TICKS_PER_REV
    out = []
    j = 0
    for b in samples:
        while j + 1 < len(samples) and b[0] - samples[j + 1][0] >= window_s:
            j += 1
        a = samples[j]
        if b[0] - a[0] >= window_s:
            out.append((b[0], (b[1] - a[1]) * k / (b[0] - a[0]), (b[2] - a[2]) * k / (b[0] - a[0])))
    return out


def own_manager(launch_pid):
    """The nodelet manager started by this test's roslaunch (a process under launch_pid),
    not any other one on the machine: a pgrep for the name once killed the manager of a
    soak run beside the test, and left this test's bridge running."""
    parents = {}
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open('/proc/%s/stat' % entry) as f:
                    parents[int(entry)] = int(f.read().rsplit(')', 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    for pid in sorted(parents):
        p = pid
        while p > 1 and p != launch_pid:
            p = parents.get(p, 0)
        if p != launch_pid:
            continue
        try:
            with open('/proc/%d/cmdline' % pid, 'rb') as f:
                cmd = f.read().split(b'\0')
        except OSError:
            continue
        if b'manager' in cmd and b'__name:=nav_manager' in cmd:
            return pid
    raise RuntimeError('no nav_manager under roslaunch (pid %d)' % launch_pid)


def watchdog(out):
    port = free_port()
    env = ros_env(port)
    log = os.path.join(out, 'watchdog.lcmlog')
    procs = []
    try:
        procs.append(subprocess.Popen(['lcm-logger', '--lcm-url=' + URL, '--force', '--quiet', log]))
        procs.append(subprocess.Popen(['rosrun', 'nav_hil', 'mcu_emulator', '--lcm-url', URL,
                                       '--watchdog-s', '0.3'], env=env,
                                      stdout=open(os.path.join(out, 'emulator.log'), 'w'),
                                      stderr=subprocess.STDOUT))
        launch = subprocess.Popen(['roslaunch', '-p', str(port), 'nav_hil', 'bridge_only.launch',
                                   'world:=' + WORLD, 'lcm_url:=' + URL], env=env,
                                  stdout=open(os.path.join(out, 'roslaunch.log'), 'w'),
                                  stderr=subprocess.STDOUT)
        procs.append(launch)
        time.sleep(8)  # master, manager, bridge
        procs.append(subprocess.Popen(['rostopic', 'pub', '-r', '50', '/wheel_cmd',
                                       'nav_stack_msgs/WheelSpeeds', '{left: 0.3, right: 0.3}'],
                                      env=env, stdout=subprocess.DEVNULL))
        time.sleep(4)  # up to speed
        pid = own_manager(launch.pid)
        t_kill = time.time()
        os.kill(pid, signal.SIGKILL)  # the bridge dies without last words
        time.sleep(2)
    finally:
        for p in reversed(procs):
            stop(p)
    events = read_lcm_log(log)
    offset = mcu_clock_offset(events)  # the kill is in PC time
    samples = encoder_samples(events, offset)
    # The brake is exponential (tau 0.02 s), so the last tick can come at any time after
    # it: "stopped" is the speed over 50 ms, which resolves 5 mm/s, not over one packet
    # period, which reads any late tick as 23 mm/s.
    speeds = rim_speeds(samples, STOP_WINDOW_S)
    before = [max(l, r) for t, l, r in speeds if t_kill - 1.0 <= t < t_kill]
    after = [(t, max(abs(l), abs(r))) for t, l, r in speeds if t >= t_kill]
    # First instant after which both wheels stay below 5 mm/s.
    t_stop = None
    for i, (t, v) in enumerate(after):
        if all(w < 0.005 for _, w in after[i:]):
            t_stop = t
            break
    trips = [t for t, tripped, _ in status_samples(events, offset) if t >= t_kill and tripped]
    result = {
        'speed_before_kill_mps': min(before) if before else None,
        'stopped_after_s': None if t_stop is None else t_stop - t_kill,
        'watchdog_tripped_after_s': trips[0] - t_kill if trips else None,
        'encoder_packets': len(samples),
    }
    return result


def bag_odometry(path):
    import rosbag  # Debian's python3-rosbag
    poses = []
    with rosbag.Bag(path) as bag:
        for _, m, _ in bag.read_messages(topics=['/odom']):
            q = m.pose.pose.orientation
            poses.append((m.pose.pose.position.x, m.pose.pose.position.y,
                          2 * math.atan2(q.z, q.w)))
    return poses


def seq_span(events, channel, upto=None):
    """Packets of `channel` in the log, and the span of their seq numbers (last - first + 1):
    the fraction missing inside the span is the loss on the wire, whenever the logger
    started and stopped. Both types carry seq right after fingerprint and utime. With
    `upto`, also how many of them have a seq up to that one (seen_upto)."""
    seqs = sorted({struct.unpack('>i', data[16:20])[0] for _, c, data in events
                   if c == channel and len(data) >= 20})
    out = {'seen': len(seqs), 'span': seqs[-1] - seqs[0] + 1 if seqs else 0}
    if upto is not None:
        out['seen_upto'] = sum(1 for q in seqs if q <= upto)
    return out


def bridge_diagnostics(bag_path):
    """The bridge's last diagnostic values in the recorded run (its own counters: packets
    accepted, the sequence gaps it saw, the latencies it measured), as numbers."""
    import rosbag  # Debian's python3-rosbag
    values = None
    with rosbag.Bag(bag_path) as bag:
        for _, msg, _ in bag.read_messages(topics=['/diagnostics']):
            for status in msg.status:
                if 'LCM bridge' in status.name:
                    values = {kv.key: float(kv.value) for kv in status.values
                              if re.match(r'^-?[0-9.e+-]+$', kv.value)}
    return values


def emulator_counts(path):
    """The counts mcu_emulator prints when it stops: commands received and how many of
    them it dropped on purpose (--loss), uplink packets (encoders, status, sonar) and how
    many of those it did not send; None when the line is missing."""
    pattern = re.compile(r'mcu_emulator: stopped; (\d+) commands \((\d+) lost on purpose\).*'
                         r'; (\d+) packets sent \((\d+) lost on purpose\); last command seq (-?\d+)')
    with open(path, errors='replace') as f:
        for line in f:
            m = pattern.search(line)
            if m:
                received, dropped, sent, lost, last = (int(g) for g in m.groups())
                return {'commands': received, 'commands_lost': dropped,
                        'uplink': sent, 'uplink_lost': lost, 'last_command_seq': last}
    return None


def route(out):
    live_dir = os.path.join(out, 'live')
    os.makedirs(live_dir, exist_ok=True)
    r = subprocess.run(['rosrun', 'nav_sim', 'run_scenario', '--world', WORLD, '--out', live_dir,
                        '--launch', 'nav_hil/hil_scenario.launch', '--record',
                        '--real-time-factor', '1', '--timeout', '200', '--wall-timeout', '400',
                        '--arg', 'loss:=0.3', '--arg', 'lcm_log:=true'],
                       capture_output=True, text=True, timeout=600)
    result = {'run_scenario_exit': r.returncode, 'run_scenario_stderr': r.stderr[-2000:]}
    if r.returncode != 0:
        return result
    with open(os.path.join(live_dir, 'metrics.json')) as f:
        result['metrics'] = json.load(f)
    with open(os.path.join(live_dir, 'roslaunch.log'), errors='replace') as f:
        result['latency'] = [line.strip() for line in f if 'BRIDGE_LATENCY' in line]
    result['emulator'] = emulator_counts(os.path.join(live_dir, 'roslaunch.log'))
    result['bridge'] = bridge_diagnostics(os.path.join(live_dir, 'run.bag'))
    # Replay: the logged link into a listen-only bridge, four times real time; rosbag
    # record is subscribed before the bridge loads (the load waits 8 s).
    log = os.path.join(live_dir, 'link.lcmlog')
    events = read_lcm_log(log)
    last = result['emulator']['last_command_seq'] if result['emulator'] else None
    result['wire'] = {'NAV_MOTOR_CMD': seq_span(events, 'NAV_MOTOR_CMD', upto=last),
                      'NAV_ENCODERS': seq_span(events, 'NAV_ENCODERS')}
    result['logged_packets'] = {ch: sum(1 for _, c, _ in events if c == ch)
                                for ch in sorted({c for _, c, _ in events})}
    port = free_port()
    env = ros_env(port)
    replay_bag = os.path.join(out, 'replay.bag')
    launch = subprocess.Popen(['roslaunch', '-p', str(port), 'nav_hil', 'bridge_only.launch',
                               'world:=' + WORLD, 'lcm_url:=file://%s?speed=4' % log,
                               'max_packet_age_s:=0', 'send_commands:=false',
                               'launch_prefix:=bash -c "sleep 8; exec \\"$0\\" \\"$@\\""'],
                              env=env, stdout=open(os.path.join(out, 'replay_roslaunch.log'), 'w'),
                              stderr=subprocess.STDOUT)
    time.sleep(2)
    recorder = subprocess.Popen(['rosbag', 'record', '-O', replay_bag, '/odom'], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    duration = (events[-1][0] - events[0][0]) * 1e-6 if events else 0.0
    time.sleep(8 + duration / 4 + 5)
    stop(recorder)
    stop(launch)
    live = bag_odometry(os.path.join(live_dir, 'run.bag'))
    replay = bag_odometry(replay_bag)
    result['live_odom'] = len(live)
    result['replay_odom'] = len(replay)
    # Align on the first pose that has moved (poses at rest repeat) of whichever bag
    # started later (a subscriber misses what was published before it connected).
    offset = None
    for first, second, sign in ((live, replay, 1), (replay, live, -1)):
        anchor = next((i for i, p in enumerate(first) if abs(p[0]) > 1e-3), None)
        if anchor is None:
            continue
        j = next((j for j, p in enumerate(second) if p == first[anchor]), None)
        if j is not None:
            offset = sign * (j - anchor)
            break
    result['offset'] = offset
    if offset is not None:
        pairs = [(live[i], replay[i + offset]) for i in range(len(live))
                 if 0 <= i + offset < len(replay)]
        result['compared'] = len(pairs)
        result['max_difference_m'] = max(
            (math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in pairs), default=None)
        result['final_live'] = live[-1]
        result['final_replay'] = replay[-1]
    return result


def main():
    mode, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    network_up()
    result = {'watchdog': watchdog, 'route': route}[mode](out)
    with open(os.path.join(out, 'result.json'), 'w') as f:
        json.dump(result, f, indent=2)
    print(json.dumps(result, indent=2))


if __name__ == '__main__':
    main()
