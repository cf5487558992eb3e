#!/usr/bin/env python3
"""The workstation's side of test_two_hosts.py, run in the workstation's network namespace:
waits until rviz and the bag recorder there are connected to the robot's topics and the
localizer publishes /pose, sends the goal as rviz's 2D Nav Goal tool does (one
geometry_msgs/PoseStamped on /move_base_simple/goal, frame map), waits until the robot has
stopped at it, and prints one JSON line: the goal, the robot's final true pose, the times.

    workstation_goal.py GOAL_X GOAL_Y TIMEOUT_S"""
import json
import math
import sys
import time

import rosgraph
import rospy
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry


def subscribed(master, topic, node):
    """Whether a node named node (rviz's name ends in a number of its own) subscribes to topic."""
    _, subs, _ = master.getSystemState()
    return any(name == topic and any(n == node or n.startswith(node + '_') for n in nodes) for name, nodes in subs)


def wait_for(what, predicate, deadline):
    """Polls predicate until it holds; a wall-clock deadline (sim time stands still until
    the recorder is connected)."""
    while not predicate():
        if rospy.is_shutdown() or time.monotonic() > deadline:
            raise SystemExit('workstation_goal: timed out waiting for ' + what)
        time.sleep(0.05)


def main():
    goal_x, goal_y, timeout_s = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
    deadline = time.monotonic() + timeout_s
    rospy.init_node('workstation_goal')
    master = rosgraph.Master(rospy.get_name())
    state = {'pose': None, 'truth': None, 'moved': False, 'still_since': None}

    def on_truth(msg):
        state['truth'] = msg
        v = msg.twist.twist
        if math.hypot(v.linear.x, v.linear.y) > 0.005 or abs(v.angular.z) > 0.01:
            state['moved'] = state['goal_sent'] is not None
            state['still_since'] = None
        elif state['still_since'] is None:
            state['still_since'] = msg.header.stamp.to_sec()

    state['goal_sent'] = None
    rospy.Subscriber('/pose', PoseWithCovarianceStamped, lambda m: state.update(pose=m), queue_size=1)
    rospy.Subscriber('/ground_truth', Odometry, on_truth, queue_size=50)
    goal_pub = rospy.Publisher('/move_base_simple/goal', PoseStamped, queue_size=1)
    for topic, node in (('/plan', '/rviz'), ('/nav200/reflectors', '/ws_record'), ('/joint_states', '/ws_record')):
        wait_for('%s to subscribe to %s' % (node, topic), lambda t=topic, n=node: subscribed(master, t, n),
                 deadline)
    wait_for('/pose from the robot', lambda: state['pose'] is not None, deadline)
    wait_for('the planner to subscribe to /move_base_simple/goal', lambda: goal_pub.get_num_connections() > 0,
             deadline)
    goal = PoseStamped()
    goal.header.frame_id = 'map'
    goal.header.stamp = rospy.Time.now()
    goal.pose.position.x, goal.pose.position.y = goal_x, goal_y
    goal.pose.orientation.w = 1.0
    state['goal_sent'] = rospy.get_time()
    goal_pub.publish(goal)

    def stopped():
        t = state['truth']
        return state['moved'] and state['still_since'] is not None and \
            t.header.stamp.to_sec() - state['still_since'] > 1.0

    wait_for('the robot to move and stop again', stopped, deadline)
    t = state['truth']
    p, q = t.pose.pose.position, t.pose.pose.orientation
    print(json.dumps({'goal': [goal_x, goal_y], 'final': [p.x, p.y, 2.0 * math.atan2(q.z, q.w)],
                      'goal_sent_s': state['goal_sent'], 'stopped_s': state['still_since']}))


if __name__ == '__main__':
    main()
