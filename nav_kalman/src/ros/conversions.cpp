#include "conversions.h"

#include <nav_ros_util/ros/yaw.h>
#include <cmath>

namespace nav_kalman {

std::optional<WheelSample> toWheelSample(const sensor_msgs::JointState& msg,
                                         const std::string& left, const std::string& right) {
  int li = -1, ri = -1;
  for (size_t i = 0; i < msg.name.size(); ++i) {
    if (msg.name[i] == left) li = static_cast<int>(i);
    if (msg.name[i] == right) ri = static_cast<int>(i);
  }
  const int n = static_cast<int>(std::min(msg.position.size(), msg.velocity.size()));
  if (li < 0 || ri < 0 || li >= n || ri >= n) return std::nullopt;
  WheelSample s;
  s.t_s = msg.header.stamp.toSec();
  s.left_rad = msg.position[li];
  s.right_rad = msg.position[ri];
  s.left_radps = msg.velocity[li];
  s.right_radps = msg.velocity[ri];
  return s;
}

ReflectorScan toScan(const nav_stack_msgs::ReflectorScan& msg) {
  ReflectorScan s;
  s.stamp_s = msg.header.stamp.toSec();
  s.scan_time_s = msg.scan_time;
  s.range_m.assign(msg.range.begin(), msg.range.end());
  s.bearing_rad.assign(msg.bearing.begin(), msg.bearing.end());
  s.id.assign(msg.id.begin(), msg.id.end());
  return s;
}

Eigen::Vector3d toPose3(const geometry_msgs::Pose& pose) {
  return {pose.position.x, pose.position.y, nav_ros_util::yawOf(pose.orientation)};
}

Eigen::Matrix3d toCovariance3(const boost::array<double, 36>& c) {
  // Rows/columns 0 (x), 1 (y), 5 (yaw) of the 6x6 (x, y, z, roll, pitch, yaw).
  const size_t idx[3] = {0, 1, 5};
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) out(r, k) = c[6 * idx[r] + idx[k]];
  }
  return out;
}

SensorPose toSensorPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  SensorPose p;
  p.t_s = msg.header.stamp.toSec();
  p.pose = toPose3(msg.pose.pose);
  p.covariance = toCovariance3(msg.pose.covariance);
  return p;
}

geometry_msgs::PoseWithCovarianceStamped toMsg(const StateVector& state,
                                               const StateMatrix& covariance,
                                               const ros::Time& stamp, const std::string& frame) {
  geometry_msgs::PoseWithCovarianceStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.pose.pose.position.x = state(kX);
  m.pose.pose.position.y = state(kY);
  m.pose.pose.orientation = nav_ros_util::yawToQuaternion(state(kTheta));
  const size_t idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) m.pose.covariance[6 * idx[r] + idx[k]] = covariance(r, k);
  }
  return m;
}

geometry_msgs::TransformStamped mapToOdom(const Eigen::Vector3d& map_base,
                                          const geometry_msgs::Pose& odom_base,
                                          const ros::Time& stamp, const std::string& map_frame,
                                          const std::string& odom_frame) {
  const Eigen::Vector3d ob = toPose3(odom_base);
  // T_map_odom = T_map_base * T_odom_base^-1, in 2-D: yaw_mo = yaw_mb - yaw_ob,
  // p_mo = p_mb - R(yaw_mo) p_ob.
  const double yaw = map_base(2) - ob(2);
  const double c = std::cos(yaw), s = std::sin(yaw);
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = map_frame;
  t.child_frame_id = odom_frame;
  t.transform.translation.x = map_base(0) - (c * ob(0) - s * ob(1));
  t.transform.translation.y = map_base(1) - (s * ob(0) + c * ob(1));
  t.transform.rotation = nav_ros_util::yawToQuaternion(yaw);
  return t;
}

}  // namespace nav_kalman
