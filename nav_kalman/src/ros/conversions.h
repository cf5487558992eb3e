// Conversions between ROS messages and the localizer core's plain types.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <sensor_msgs/JointState.h>

#include <optional>
#include <string>

#include "nav_kalman/localizer.h"

namespace nav_kalman {

/// The two wheel joints of a JointState (names as given); nullopt when either is missing
/// or has no position/velocity. Stamp from the header.
std::optional<WheelSample> toWheelSample(const sensor_msgs::JointState& msg,
                                         const std::string& left, const std::string& right);

ReflectorScan toScan(const nav_stack_msgs::ReflectorScan& msg);

/// nav200_link pose in map with its covariance (x, y, yaw rows/columns of the 6x6).
SensorPose toSensorPose(const geometry_msgs::PoseWithCovarianceStamped& msg);

/// x, y, yaw of a pose and its 3x3 covariance (x, y, yaw) from the 6x6.
Eigen::Vector3d toPose3(const geometry_msgs::Pose& pose);
Eigen::Matrix3d toCovariance3(const boost::array<double, 36>& covariance);

/// The state as a PoseWithCovarianceStamped (z = 0, roll = pitch = 0; the covariance of
/// z, roll, pitch set to 0 and their cross terms 0).
geometry_msgs::PoseWithCovarianceStamped toMsg(const StateVector& state,
                                               const StateMatrix& covariance,
                                               const ros::Time& stamp, const std::string& frame);

/// map->odom such that map->odom->base_link equals the filtered map->base_link:
/// T_map_odom = T_map_base * inverse(T_odom_base).
geometry_msgs::TransformStamped mapToOdom(const Eigen::Vector3d& map_base,
                                          const geometry_msgs::Pose& odom_base,
                                          const ros::Time& stamp, const std::string& map_frame,
                                          const std::string& odom_frame);

}  // namespace nav_kalman
