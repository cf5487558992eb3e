#!/usr/bin/env python3
"""Prints the main job's table: the scenarios' metrics beside the paper's numbers."""
import json
import os
import sys

out = sys.argv[1]
rows = [
    ('fig8', "Fig. 8: route 1 -> 2 -> 3, no obstacle", 'smooth route via the midway; +-2 cm (hardware, Fig. 11)'),
    ('fig9', "Fig. 9: two obstacles, found on the way", 'avoids both, reaches the goal; +-2 cm (Fig. 12)'),
    ('fig7', "Fig. 7: long run, disturbances at 100/200 s", 'back in 2 s; +-1 cm without noise, +-2 cm on hardware'),
    ('large_room', "12 x 8 m room, 24 obstacles found on the way", '(not in the paper)'),
    ('fig8_paper', "Fig. 8, the paper's controller alone", '(the paper: Fig. 5)'),
    ('fig9_paper', "Fig. 9, the paper's controller alone", '(the paper: Fig. 5)'),
    ('fig7_paper', "Fig. 7, the paper's controller alone", '(the paper: Fig. 5)'),
    ('robot_fig8', "robot.launch on emulators: Fig. 8, positioning", '(the robot PC, Fig. 11)'),
    ('robot_fig9', "robot.launch on emulators: Fig. 9, positioning", '(the robot PC, Fig. 12)'),
    ('robot_fig9_landmark', "robot.launch on emulators: Fig. 9, landmark", '(the robot PC, Fig. 12)'),
]


def fmt(v, unit='', scale=1.0, digits=3):
    if v is None:
        return '-'
    return ('%.' + str(digits) + 'f%s') % (v * scale, unit)


notes = []
print()
print('%-44s %-8s %-9s %-9s %-9s %-9s %-9s %-10s %-10s %-9s %-12s %-6s' % (
    'scenario', 'reached', 'time s', 'x ideal', 'x limit', 'xtrk mm', 'final mm', 'loc rms mm',
    'loc max mm', 'clear cm', 'recovery s', 'RTF'))
for key, name, _ in rows:
    path = os.path.join(out, key, 'metrics.json')
    if not os.path.exists(path):
        status = os.path.join(out, key, 'status.json')
        why = json.load(open(status))['reason'] if os.path.exists(status) else 'the run failed'
        print('%-44s (no metrics: %s)' % (name, why))
        continue
    m = json.load(open(path))
    if not m['reached']:
        notes.append('%s: not reached: %s' % (name, m.get('end_reason', '?')))
    if m.get('plans_missed'):
        notes.append('%s: the monitor missed %d plan(s) (made before it was connected, or lost): '
                     'replans and the time from the first plan may be off' % (name, m['plans_missed']))
    rec = ', '.join('%.2f' % r for r in m.get('recovery_s', [])) or '-'
    print('%-44s %-8s %-9s %-9s %-9s %-9s %-9s %-10s %-10s %-9s %-12s %-6s' % (
        name, 'yes' if m['reached'] else 'NO', fmt(m['time_to_goal_s'], digits=2), fmt(m['time_ratio'], digits=2),
        fmt(m.get('time_ratio_to_limit'), digits=2),
        fmt(m.get('cross_track_max_undisturbed_m'), scale=1000, digits=0),
        fmt(m['final_position_error_m'], scale=1000, digits=1), fmt(m['loc_rms_m'], scale=1000, digits=2),
        fmt(m['loc_max_m'], scale=1000, digits=2),
        fmt(m['min_clearance_m'], scale=100, digits=1), rec, fmt(m['real_time_factor'], digits=1)))
for note in notes:
    print('  ' + note)
print()
print('Obstacle detection (nav_tangent, from /scan and /sonar; obstacles unknown until sensed):')
print('%-44s %-9s %-7s %-15s %-15s %-16s %-12s' % (
    'scenario', 'detected', 'false', 'centre mm mean', 'radius mm mean', 'sight->replan s',
    'late slowdowns'))
for key, name, _ in rows:
    path = os.path.join(out, key, 'metrics.json')
    if not os.path.exists(path):
        continue
    m = json.load(open(path))
    if 'obstacles_detected' not in m:
        continue
    print('%-44s %-9s %-7s %-15s %-15s %-16s %-12s' % (
        name, '%d/%d' % (m['obstacles_detected'], len(m['detections'])), m['false_detections'],
        '%.1f (max %.1f)' % (m['detection_center_error_mean_m'] * 1000, m['detection_center_error_max_m'] * 1000),
        '%.1f (max %.1f)' % (m['detection_radius_error_mean_m'] * 1000, m['detection_radius_error_max_m'] * 1000),
        '%.2f (max %.2f)' % (m['sight_to_replan_mean_s'], m['sight_to_replan_max_s']),
        '%d of %d' % (m['late_detection_slowdowns'], m['slowdowns'])))
print()
print('The paper:')
for key, name, paper in rows:
    print('  %-44s %s' % (name, paper))
print()
print('Targets (../shared/SPEC.md): goal within 2 cm; never touch a collision circle (clear >= 0);')
print('time <= 1.15 x ideal (planned length / max wheel speed); recovery <= 0.5 s; >= 50x real time.')
print('x limit: time over the minimum time of the executed plan under the wheel limits (stop and')
print('turn at heading jumps); xtrk: the worst distance of the true position from the plan in force')
print('(track, the default controller: x limit <= 1.10 and xtrk <= 20 mm outside the 2 s after a')
print('disturbance, when the robot steers by a wrong estimate; the paper\'s controller for comparison).')
print('robot.launch on emulators: nav_bringup/robot.launch unchanged, its drivers on closed-loop')
print('device emulators (nav_hil), real time (RTF 1.0): goal within 2 cm, no contact, loc max <= 1 cm')
print('(issue 17); the NAV200 in positioning mode (its own pose) or landmark mode (raw reflectors,')
print('unlabelled).')
print('Images and metrics.json: %s/<scenario>/' % out)
