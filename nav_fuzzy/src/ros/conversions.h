// Conversions between ROS messages and the controller core's plain types.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <Eigen/Core>

#include <vector>

#include "nav_fuzzy/controller.h"

namespace nav_fuzzy {

/// x, y and yaw (REP 103, from the quaternion) of a pose.
Pose2 toPose2(const geometry_msgs::Pose& pose);
geometry_msgs::Pose toMsg(const Pose2& pose);

/// The path's points in order.
std::vector<Eigen::Vector2d> toPoints(const nav_msgs::Path& path);

/// The body twist of a differential drive: v = (l + r) / 2, w = (r - l) / wheel_base.
geometry_msgs::Twist toTwist(double left_mps, double right_mps, double wheel_base_m);

}  // namespace nav_fuzzy
