// The base's and the NAV200's outputs as ROS messages, one set for every producer: the
// LCM bridge and the NAV200 driver on the robot, the simulator on the workstation
// (library nav_drivers_ros). Frames and joint names as in nav_world/common.h.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>

#include <string>

#include <nav_drivers/encoder_odometry.h>

namespace nav_drivers {

/// left_wheel_joint and right_wheel_joint: cumulative angle (rad) and speed (rad/s).
sensor_msgs::JointState toJointState(const OdometryState& s, const ros::Time& stamp);
/// odom -> base_link pose and base_link twist; covariance left 0 (not estimated here).
nav_msgs::Odometry toOdometry(const OdometryState& s, const ros::Time& stamp,
                              const std::string& odom_frame, const std::string& base_frame);
/// The odometry's pose as the odom -> base_link transform.
geometry_msgs::TransformStamped toTransform(const nav_msgs::Odometry& odom);
/// A planar pose (the NAV200's in map) with its sigmas: covariance x, y = sigma_m^2,
/// yaw = sigma_rad^2, z, roll and pitch unknown (1e6).
geometry_msgs::PoseWithCovarianceStamped toPoseWithCovariance(double x_m, double y_m,
                                                              double yaw_rad, double sigma_m,
                                                              double sigma_rad,
                                                              const ros::Time& stamp,
                                                              const std::string& frame);
/// One transducer's reading, REP 117: +inf no echo, -inf closer than the minimum.
sensor_msgs::Range toRange(double range_m, const ros::Time& stamp, const std::string& frame,
                           double fov_rad, double min_m, double max_m);
/// "overcurrent left, undervoltage" for a mcu_status_t fault bit set.
std::string describeFaults(int flags);

}  // namespace nav_drivers
