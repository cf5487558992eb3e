#include <nav_drivers/ros/conversions.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_world/common.h>
#include <nav_drivers/nav_lcm/mcu_status_t.hpp>

#include <cstdio>
#include <stdexcept>

namespace nav_drivers {

sensor_msgs::JointState toJointState(const OdometryState& s, const ros::Time& stamp) {
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  js.name = {nav_world::frames::kLeftWheelJoint, nav_world::frames::kRightWheelJoint};
  js.position = {s.left_rad, s.right_rad};
  js.velocity = {s.left_radps, s.right_radps};
  return js;
}

nav_msgs::Odometry toOdometry(const OdometryState& s, const ros::Time& stamp,
                              const std::string& odom_frame, const std::string& base_frame) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = odom_frame;
  o.child_frame_id = base_frame;
  o.pose.pose.position.x = s.x_m;
  o.pose.pose.position.y = s.y_m;
  o.pose.pose.orientation = nav_ros_util::yawToQuaternion(s.yaw_rad);
  o.twist.twist.linear.x = s.v_mps;
  o.twist.twist.angular.z = s.omega_radps;
  return o;
}

geometry_msgs::TransformStamped toTransform(const nav_msgs::Odometry& odom) {
  geometry_msgs::TransformStamped t;
  t.header = odom.header;
  t.child_frame_id = odom.child_frame_id;
  t.transform.translation.x = odom.pose.pose.position.x;
  t.transform.translation.y = odom.pose.pose.position.y;
  t.transform.translation.z = odom.pose.pose.position.z;
  t.transform.rotation = odom.pose.pose.orientation;
  return t;
}

geometry_msgs::PoseWithCovarianceStamped toPoseWithCovariance(double x_m, double y_m,
                                                              double yaw_rad, double sigma_m,
                                                              double sigma_rad,
                                                              const ros::Time& stamp,
                                                              const std::string& frame) {
  constexpr double kUnknown = 1e6;  // z, roll, pitch: a planar sensor does not measure them
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.pose.pose.position.x = x_m;
  msg.pose.pose.position.y = y_m;
  msg.pose.pose.orientation = nav_ros_util::yawToQuaternion(yaw_rad);
  msg.pose.covariance[0] = msg.pose.covariance[7] = sigma_m * sigma_m;
  msg.pose.covariance[14] = msg.pose.covariance[21] = msg.pose.covariance[28] = kUnknown;
  msg.pose.covariance[35] = sigma_rad * sigma_rad;
  return msg;
}

nav_stack_msgs::ReflectorScan toReflectorScan(const std::vector<double>& range_m,
                                              const std::vector<double>& bearing_rad,
                                              const std::vector<int>& id, const ros::Time& stamp,
                                              double scan_time_s, const std::string& frame) {
  if (bearing_rad.size() != range_m.size() || id.size() != range_m.size()) {
    throw std::invalid_argument("toReflectorScan: " + std::to_string(range_m.size()) + " ranges, " +
                                std::to_string(bearing_rad.size()) + " bearings, " +
                                std::to_string(id.size()) + " ids");
  }
  constexpr auto kTwoPiF = static_cast<float>(nav_world::kTwoPi);  // rounds above 2 pi
  nav_stack_msgs::ReflectorScan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.scan_time = static_cast<float>(scan_time_s);
  msg.range.assign(range_m.begin(), range_m.end());
  msg.bearing.reserve(bearing_rad.size());
  for (const double b : bearing_rad) {
    const auto f = static_cast<float>(b);
    msg.bearing.push_back(f >= kTwoPiF ? 0.0F : f);
  }
  msg.id = id;
  return msg;
}

ros::Time before(const ros::Time& t, double back_s) {
  return t.toSec() > back_s ? t - ros::Duration(back_s) : t;
}

ros::Time revolutionStart(const ros::Time& received, double latency_s, double revolution_s) {
  return before(received, latency_s + revolution_s);
}

sensor_msgs::Range toRange(double range_m, const ros::Time& stamp, const std::string& frame,
                           double fov_rad, double min_m, double max_m) {
  sensor_msgs::Range r;
  r.header.stamp = stamp;
  r.header.frame_id = frame;
  r.radiation_type = sensor_msgs::Range::ULTRASOUND;
  r.field_of_view = static_cast<float>(fov_rad);
  r.min_range = static_cast<float>(min_m);
  r.max_range = static_cast<float>(max_m);
  r.range = static_cast<float>(range_m);
  return r;
}

std::string describeFaults(int flags) {
  using S = nav_lcm::mcu_status_t;
  std::string out;
  auto add = [&out](const char* what) {
    if (!out.empty()) out += ", ";
    out += what;
  };
  if (flags & S::FAULT_OVERCURRENT_LEFT) add("overcurrent left");
  if (flags & S::FAULT_OVERCURRENT_RIGHT) add("overcurrent right");
  if (flags & S::FAULT_UNDERVOLTAGE) add("undervoltage");
  if (flags & S::FAULT_BAD_COMMAND) add("bad command");
  const int known = S::FAULT_OVERCURRENT_LEFT | S::FAULT_OVERCURRENT_RIGHT | S::FAULT_UNDERVOLTAGE |
                    S::FAULT_BAD_COMMAND;
  if (flags & ~known) {
    char unknown[40];
    std::snprintf(unknown, sizeof(unknown), "unknown bits 0x%x",
                  static_cast<unsigned>(flags & ~known));
    add(unknown);
  }
  return out.empty() ? "none" : out;
}

}  // namespace nav_drivers
