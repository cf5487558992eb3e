// Conversions between the bridge core's plain types and ROS messages.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>

#include <string>

#include "nav_drivers/encoder_odometry.h"

namespace nav_drivers {

/// left_wheel_joint and right_wheel_joint: cumulative angle (rad) and speed (rad/s).
sensor_msgs::JointState toJointState(const OdometryState& s, const ros::Time& stamp);
/// odom -> base_link pose and base_link twist; covariance left 0 (not estimated here).
nav_msgs::Odometry toOdometry(const OdometryState& s, const ros::Time& stamp,
                              const std::string& odom_frame, const std::string& base_frame);
/// The odometry's pose as the odom -> base_link transform.
geometry_msgs::TransformStamped toTransform(const nav_msgs::Odometry& odom);
/// One transducer's reading, REP 117: +inf no echo, -inf closer than the minimum.
sensor_msgs::Range toRange(double range_m, const ros::Time& stamp, const std::string& frame,
                           double fov_rad, double min_m, double max_m);
/// "overcurrent left, undervoltage" for a mcu_status_t fault bit set.
std::string describeFaults(int flags);

}  // namespace nav_drivers
