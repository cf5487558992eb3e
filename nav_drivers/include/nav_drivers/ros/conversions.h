// The base's and the NAV200's outputs as ROS messages, one set for every producer: the
// LCM bridge and the NAV200 driver on the robot, the simulator on the workstation
// (library nav_drivers_ros). Frames and joint names as in nav_world/common.h.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/Range.h>

#include <string>
#include <vector>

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
/// One revolution's reflectors as /nav200/reflectors (SPEC): ranges (m) and bearings (rad,
/// [0, 2 pi) counter-clockwise in `frame`) as float32, ids as given (-1: none). A bearing so
/// close below 2 pi that float32 rounds it up to 2 pi is written as 0, the same direction,
/// so that the message keeps its [0, 2 pi). Throws std::invalid_argument when the three
/// lengths differ.
nav_stack_msgs::ReflectorScan toReflectorScan(const std::vector<double>& range_m,
                                              const std::vector<double>& bearing_rad,
                                              const std::vector<int>& id, const ros::Time& stamp,
                                              double scan_time_s, const std::string& frame);
/// `t` minus `back_s` (>= 0), or `t` itself when that would be before time 0 (a simulated
/// clock that has just started: ros::Time cannot hold a negative time, and throws).
ros::Time before(const ros::Time& t, double back_s);

/// The stamp of a NAV350 landmark answer received at `received`: when the head passed
/// bearing 0 of the revolution it reports, `latency_s` (device and line) plus one
/// revolution earlier; `received` itself when that would be before time 0 (sim time just
/// started).
ros::Time revolutionStart(const ros::Time& received, double latency_s, double revolution_s);
/// One transducer's reading, REP 117: +inf no echo, -inf closer than the minimum.
sensor_msgs::Range toRange(double range_m, const ros::Time& stamp, const std::string& frame,
                           double fov_rad, double min_m, double max_m);
/// "overcurrent left, undervoltage" for a mcu_status_t fault bit set.
std::string describeFaults(int flags);

}  // namespace nav_drivers
