#include <nav_drivers/ros/conversions.h>

#include <gtest/gtest.h>
#include <nav_drivers/nav350_session.h>
#include <nav_world/common.h>
#include <nav_drivers/nav_lcm/mcu_status_t.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fake_port.h"
#include "golden_telegrams.h"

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

// The NAV350 in landmark mode to the message, value by value: the golden answer's bytes as
// the device sends them, through Nav350Session (mm -> m, mdeg -> rad, the mount's angle
// offset, wrapped; the device's ids) and toReflectorScan / revolutionStart (float32; the
// stamp back-dated by the latency and one revolution).
TEST(Conversions, Nav350GoldenAnswerToReflectorScanValueByValue) {
  using Bytes = std::vector<uint8_t>;
  const auto bytes = [](const std::string& s) { return Bytes(s.begin(), s.end()); };
  testing::FakePort port;
  port.device = [&](const Bytes& request) {
    if (request == bytes("\x02sMN mNEVAChangeState 3\x03")) {
      return bytes("\x02sAN mNEVAChangeState 0 3\x03");
    }
    if (request == bytes(golden::kNav350LandmarkRequest)) {
      return bytes(golden::kNav350LandmarkAnswer);
    }
    return Bytes{};
  };
  Nav350SessionOptions options;
  options.use_device_ids = true;
  options.angle_offset_rad = 270.0 * nav_world::kRadPerDeg;  // 90 + 270 wraps to 0
  options.reply_timeout_s = 0.05;
  Nav350Session session(port, options);
  ASSERT_TRUE(session.connect());
  const auto scan = session.requestLandmarks();
  ASSERT_TRUE(scan.has_value());
  const auto msg =
      toReflectorScan(scan->range_m, scan->bearing_rad, scan->id,
                      revolutionStart(ros::Time(100.0), 0.05, 0.125), 0.125, "nav200_link");
  EXPECT_EQ(msg.header.frame_id, "nav200_link");
  EXPECT_EQ(msg.header.stamp, ros::Time(99.825));
  EXPECT_FLOAT_EQ(msg.scan_time, 0.125F);
  ASSERT_EQ(msg.range.size(), 2U);
  ASSERT_EQ(msg.bearing.size(), 2U);
  EXPECT_FLOAT_EQ(msg.range[0], 8.0F);  // 1F40 mm
  EXPECT_FLOAT_EQ(msg.range[1], 5.0F);  // 1388 mm
  EXPECT_GE(msg.bearing[0], 0.0F);      // 15F90 mdeg = 90 deg, + 270 deg
  EXPECT_LT(msg.bearing[0], 1e-6F);
  EXPECT_NEAR(msg.bearing[1], nav_world::kPi / 2.0, 1e-6);  // 2BF20 mdeg = 180 deg, + 270
  EXPECT_EQ(msg.id, (std::vector<int>{7, -1}));  // the second has no optional block: no id
}

TEST(Conversions, ReflectorScanKeepsItsBearingRangeAndChecksItsLengths) {
  // Just below 2 pi in double is 2 pi in float32: written as 0, the same direction.
  const auto msg = toReflectorScan({1.0, 2.0}, {nav_world::kTwoPi - 1e-9, 1.0}, {-1, 3},
                                   ros::Time(5.0), 0.0, "nav200_link");
  EXPECT_EQ(msg.bearing[0], 0.0F);
  EXPECT_FLOAT_EQ(msg.bearing[1], 1.0F);
  EXPECT_LT(static_cast<double>(msg.bearing[1]), nav_world::kTwoPi);
  EXPECT_THROW(toReflectorScan({1.0}, {}, {-1}, ros::Time(5.0), 0.0, "f"), std::invalid_argument);
  EXPECT_THROW(toReflectorScan({1.0}, {0.0}, {}, ros::Time(5.0), 0.0, "f"), std::invalid_argument);
  // A revolution that would start before time 0 (sim time just begun) keeps the receipt.
  EXPECT_EQ(revolutionStart(ros::Time(0.1), 0.05, 0.125), ros::Time(0.1));
  EXPECT_EQ(revolutionStart(ros::Time(1.0), 0.05, 0.125), ros::Time(0.825));
}

TEST(Conversions, AStampBeforeTimeZeroKeepsTheTimeInsteadOfThrowing) {
  // The drivers and the bridge stamp "received minus a delay"; a simulated clock at 0.29 s
  // and an LMS291 scan 0.3 s old once threw out of ros::Time and took the manager down.
  EXPECT_EQ(before(ros::Time(0.29), 0.3), ros::Time(0.29));
  EXPECT_EQ(before(ros::Time(0.0), 0.1), ros::Time(0.0));
  EXPECT_EQ(before(ros::Time(2.0), 0.5), ros::Time(1.5));
  EXPECT_EQ(before(ros::Time(2.0), 0.0), ros::Time(2.0));
}

}  // namespace
}  // namespace nav_drivers
