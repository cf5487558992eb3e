#include <nav_drivers/ros/conversions.h>

#include <gtest/gtest.h>
#include <nav_drivers/nav_lcm/mcu_status_t.hpp>

#include <cmath>
#include <limits>

namespace nav_drivers {
namespace {

TEST(Conversions, JointStateNamesTheWheelJoints) {
  OdometryState s;
  s.left_rad = 1.5;
  s.right_rad = -2.0;
  s.left_radps = 0.1;
  s.right_radps = 0.2;
  const auto js = toJointState(s, ros::Time(5.0));
  ASSERT_EQ(js.name.size(), 2U);
  EXPECT_EQ(js.name[0], "left_wheel_joint");
  EXPECT_EQ(js.name[1], "right_wheel_joint");
  EXPECT_DOUBLE_EQ(js.position[1], -2.0);
  EXPECT_DOUBLE_EQ(js.velocity[0], 0.1);
  EXPECT_EQ(js.header.stamp, ros::Time(5.0));
}

TEST(Conversions, OdometryAndItsTransformAgree) {
  OdometryState s;
  s.x_m = 1.0;
  s.y_m = 2.0;
  s.yaw_rad = M_PI / 2;
  s.v_mps = 0.3;
  s.omega_radps = 0.1;
  const auto o = toOdometry(s, ros::Time(1.0), "odom", "base_link");
  EXPECT_EQ(o.header.frame_id, "odom");
  EXPECT_EQ(o.child_frame_id, "base_link");
  EXPECT_NEAR(o.pose.pose.orientation.z, std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(o.pose.pose.orientation.w, std::cos(M_PI / 4), 1e-12);
  EXPECT_DOUBLE_EQ(o.twist.twist.linear.x, 0.3);
  const auto t = toTransform(o);
  EXPECT_EQ(t.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(t.transform.translation.y, 2.0);
  EXPECT_DOUBLE_EQ(t.transform.rotation.z, o.pose.pose.orientation.z);
}

TEST(Conversions, APlanarPoseHasItsSigmasAndUnknownZRollPitch) {
  const auto m = toPoseWithCovariance(1.0, -2.0, M_PI, 0.01, 0.002, ros::Time(3.0), "map");
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(m.header.stamp, ros::Time(3.0));
  EXPECT_DOUBLE_EQ(m.pose.pose.position.y, -2.0);
  EXPECT_NEAR(std::abs(m.pose.pose.orientation.z), 1.0, 1e-12);
  const auto& c = m.pose.covariance;
  EXPECT_DOUBLE_EQ(c[0], 1e-4);   // x
  EXPECT_DOUBLE_EQ(c[7], 1e-4);   // y
  EXPECT_DOUBLE_EQ(c[35], 4e-6);  // yaw
  EXPECT_GE(c[14], 1e6);          // z, roll, pitch: not measured
  EXPECT_GE(c[21], 1e6);
  EXPECT_GE(c[28], 1e6);
  EXPECT_DOUBLE_EQ(c[1], 0.0);  // no correlations claimed
}

TEST(Conversions, RangeFollowsRep117) {
  const auto inf = std::numeric_limits<double>::infinity();
  const auto r = toRange(inf, ros::Time(1.0), "sonar_3_link", 0.5, 0.05, 3.0);
  EXPECT_EQ(r.radiation_type, sensor_msgs::Range::ULTRASOUND);
  EXPECT_TRUE(std::isinf(r.range) && r.range > 0);
  EXPECT_EQ(r.header.frame_id, "sonar_3_link");
  EXPECT_TRUE(std::isinf(toRange(-inf, ros::Time(1.0), "s", 0.5, 0.05, 3.0).range));
}

TEST(Conversions, FaultsAreSpelledOut) {
  using S = nav_lcm::mcu_status_t;
  EXPECT_EQ(describeFaults(0), "none");
  EXPECT_EQ(describeFaults(S::FAULT_OVERCURRENT_LEFT | S::FAULT_UNDERVOLTAGE),
            "overcurrent left, undervoltage");
  EXPECT_EQ(describeFaults(0x100), "unknown bits 0x100");
}

}  // namespace
}  // namespace nav_drivers
