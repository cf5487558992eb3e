#include "conversions.h"

#include <nav_ros_util/ros/yaw.h>
#include <cmath>

namespace nav_fuzzy {

Pose2 toPose2(const geometry_msgs::Pose& pose) {
  return Pose2{pose.position.x, pose.position.y, nav_ros_util::yawOf(pose.orientation)};
}

geometry_msgs::Pose toMsg(const Pose2& pose) {
  geometry_msgs::Pose m;
  m.position.x = pose.x_m;
  m.position.y = pose.y_m;
  m.orientation = nav_ros_util::yawToQuaternion(pose.yaw_rad);
  return m;
}

std::vector<Eigen::Vector2d> toPoints(const nav_msgs::Path& path) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(path.poses.size());
  for (const auto& p : path.poses) out.emplace_back(p.pose.position.x, p.pose.position.y);
  return out;
}

geometry_msgs::Twist toTwist(double left_mps, double right_mps, double wheel_base_m) {
  geometry_msgs::Twist t;
  t.linear.x = 0.5 * (left_mps + right_mps);
  t.angular.z = (right_mps - left_mps) / wheel_base_m;
  return t;
}

}  // namespace nav_fuzzy
