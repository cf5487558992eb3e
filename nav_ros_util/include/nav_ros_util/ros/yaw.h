// Planar headings and quaternions: the stack's one conversion (REP 103 yaw, rad).
#pragma once

#include <geometry_msgs/Quaternion.h>

#include <cmath>

namespace nav_ros_util {

/// Yaw of a quaternion (Z-Y-X convention, as tf2::getYaw), in (-pi, pi].
inline double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

/// The rotation by `yaw` about z.
inline geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

}  // namespace nav_ros_util
