#!/usr/bin/env bash
# Checks this shell's ROS network settings against the robot's master, end to end, and
# says what to set and where when one is wrong (README, "Two machines"):
#
#   export ROS_MASTER_URI=http://<robot>:11311 ROS_IP=<this machine's address>
#   scripts/check_network.sh [--timeout S]
#
# Run it on the rviz workstation (or on the robot PC) in the shell that starts rviz or
# roslaunch. Exit 0: the master answers and the robot reaches this machine back; 1: a
# line marked FAIL says what to fix. Needs only Debian's python3-rospy.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec /usr/bin/python3 "${repo}/nav_ros_util/scripts/check_network" "$@"
