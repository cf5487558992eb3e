// Round trips of src/ros/conversions and the world-file options (no master).
#include <gtest/gtest.h>

#include <cmath>

#include "../src/ros/conversions.h"
#include "../src/ros/pipeline.h"

namespace nav_kalman {
namespace {

TEST(Conversions, WheelSampleByJointName) {
  sensor_msgs::JointState js;
  js.header.stamp = ros::Time(12, 500000000);
  js.name = {"right_wheel_joint", "caster", "left_wheel_joint"};
  js.position = {2.0, 9.0, 1.0};
  js.velocity = {0.2, 9.0, 0.1};
  const auto s = toWheelSample(js, "left_wheel_joint", "right_wheel_joint");
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->t_s, 12.5);
  EXPECT_DOUBLE_EQ(s->left_rad, 1.0);
  EXPECT_DOUBLE_EQ(s->right_radps, 0.2);
  js.velocity.clear();  // no velocities: unusable
  EXPECT_FALSE(toWheelSample(js, "left_wheel_joint", "right_wheel_joint").has_value());
  js.velocity = {0.2, 9.0, 0.1};
  js.name[2] = "left_wheel";
  EXPECT_FALSE(toWheelSample(js, "left_wheel_joint", "right_wheel_joint").has_value());
}

TEST(Conversions, PoseWithCovarianceRoundTrip) {
  StateVector x;
  x << 1.5, -2.0, 2.5, 0.3, 0.1, 0.002, -0.001;
  StateMatrix P = StateMatrix::Identity() * 0.01;
  P(0, 2) = P(2, 0) = 0.002;
  const auto msg = toMsg(x, P, ros::Time(3.0), "map");
  EXPECT_EQ(msg.header.frame_id, "map");
  const Eigen::Vector3d pose = toPose3(msg.pose.pose);
  EXPECT_DOUBLE_EQ(pose(0), 1.5);
  EXPECT_NEAR(pose(2), 2.5, 1e-12);
  const Eigen::Matrix3d c = toCovariance3(msg.pose.covariance);
  EXPECT_DOUBLE_EQ(c(0, 2), 0.002);
  EXPECT_DOUBLE_EQ(msg.pose.covariance[5], 0.002);  // x-yaw in the 6x6
  EXPECT_DOUBLE_EQ(msg.pose.covariance[14], 0.0);   // z unused
}

TEST(Conversions, MapToOdomComposesToTheFilteredPose) {
  const Eigen::Vector3d map_base(2.0, 1.0, 0.8);
  geometry_msgs::Pose odom_base;
  odom_base.position.x = 0.5;
  odom_base.position.y = -0.3;
  odom_base.orientation.z = std::sin(0.25);
  odom_base.orientation.w = std::cos(0.25);  // yaw 0.5
  const auto t = mapToOdom(map_base, odom_base, ros::Time(1.0), "map", "odom");
  EXPECT_EQ(t.header.frame_id, "map");
  EXPECT_EQ(t.child_frame_id, "odom");
  // map->odom then odom->base_link gives map->base_link.
  const double yaw_mo = 2.0 * std::atan2(t.transform.rotation.z, t.transform.rotation.w);
  const double c = std::cos(yaw_mo), s = std::sin(yaw_mo);
  EXPECT_NEAR(t.transform.translation.x + c * 0.5 - s * -0.3, 2.0, 1e-12);
  EXPECT_NEAR(t.transform.translation.y + s * 0.5 + c * -0.3, 1.0, 1e-12);
  EXPECT_NEAR(yaw_mo + 0.5, 0.8, 1e-12);
}

TEST(Conversions, OptionsFromTheFig9World) {
  const PipelineOptions o = optionsFromWorld(std::string(NAV_WORLD_DIR) + "/fig9.yaml");
  EXPECT_EQ(o.localizer.reflectors.size(), 8u);
  EXPECT_DOUBLE_EQ(o.localizer.wheel_radius_m, 0.075);
  EXPECT_DOUBLE_EQ(o.localizer.wheel_base_m, 0.40);
  EXPECT_NEAR(o.localizer.range_sigma_fraction, 0.03 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(o.localizer.bearing_sigma_rad, 0.1 / std::sqrt(3.0) * M_PI / 180.0, 1e-12);
  EXPECT_THROW(optionsFromWorld("/nonexistent.yaml"), std::exception);
}

}  // namespace
}  // namespace nav_kalman
