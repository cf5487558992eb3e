// Round trips of src/ros/conversions (message types only, no master).
#include <gtest/gtest.h>

#include <cmath>

#include "../src/ros/conversions.h"

namespace nav_fuzzy {
namespace {

TEST(Conversions, PoseRoundTrip) {
  for (double yaw : {0.0, 1.0, -2.5, 3.1}) {
    const Pose2 p{1.5, -0.25, yaw};
    const Pose2 back = toPose2(toMsg(p));
    EXPECT_DOUBLE_EQ(back.x_m, 1.5);
    EXPECT_DOUBLE_EQ(back.y_m, -0.25);
    EXPECT_NEAR(back.yaw_rad, yaw, 1e-12);
  }
}

TEST(Conversions, YawFromAGeneralQuaternion) {
  // 90 deg about z.
  geometry_msgs::Pose m;
  m.orientation.z = std::sqrt(0.5);
  m.orientation.w = std::sqrt(0.5);
  EXPECT_NEAR(toPose2(m).yaw_rad, M_PI / 2, 1e-12);
}

TEST(Conversions, TwistOfADifferentialDrive) {
  const auto t = toTwist(0.2, 0.4, 0.4);
  EXPECT_DOUBLE_EQ(t.linear.x, 0.3);
  EXPECT_DOUBLE_EQ(t.angular.z, 0.5);  // right faster: turning left, REP 103 positive
}

TEST(Conversions, PathPoints) {
  nav_msgs::Path path;
  path.poses.resize(2);
  path.poses[1].pose.position.x = 2.0;
  const auto points = toPoints(path);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[1].x(), 2.0);
}

}  // namespace
}  // namespace nav_fuzzy
