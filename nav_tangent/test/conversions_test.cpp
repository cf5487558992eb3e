// Round trips of src/ros/conversions (message types only, no master).
#include <gtest/gtest.h>

#include <cmath>

#include "../src/ros/conversions.h"

namespace nav_tangent {
namespace {

TEST(Conversions, PointRoundTrip) {
  const Eigen::Vector2d p(1.25, -3.5);
  const auto back = toEigen(toMsg(p));
  EXPECT_DOUBLE_EQ(back.x(), 1.25);
  EXPECT_DOUBLE_EQ(back.y(), -3.5);
  EXPECT_DOUBLE_EQ(toMsg(p).z, 0.0);
}

TEST(Conversions, CirclesRoundTrip) {
  const std::vector<Circle> circles{{{2.10, 3.45}, 0.2}, {{2.80, 2.25}, 0.25}};
  const auto msg = toMsg(circles, "map");
  EXPECT_EQ(msg.header.frame_id, "map");
  const auto back = toCircles(msg);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[1].center.y(), 2.25);
  EXPECT_DOUBLE_EQ(back[1].radius, 0.25);
  EXPECT_EQ(msg.obstacles[1].id, 1u);
}

TEST(Conversions, PathIsSampledAndFacesForward) {
  Path path;
  path.segments.push_back(Segment::line({0, 0}, {1, 0}));
  path.segments.push_back(Segment::arc({1, 1}, 1.0, -M_PI / 2, M_PI / 2));  // up to (2, 1)
  const auto msg = toMsg(path, 0.02, "map");
  ASSERT_GE(msg.poses.size(), 2u);
  EXPECT_EQ(msg.header.frame_id, "map");
  for (size_t i = 1; i < msg.poses.size(); ++i) {
    const auto& a = msg.poses[i - 1].pose.position;
    const auto& b = msg.poses[i].pose.position;
    ASSERT_LE(std::hypot(b.x - a.x, b.y - a.y), 0.02 + 1e-12);
  }
  // First pose faces +x, the last (end of a quarter turn left) faces +y.
  EXPECT_NEAR(msg.poses.front().pose.orientation.z, 0.0, 1e-9);
  const auto& q = msg.poses.back().pose.orientation;
  EXPECT_NEAR(2.0 * std::atan2(q.z, q.w), M_PI / 2, 0.02);
  EXPECT_NEAR(msg.poses.back().pose.position.x, 2.0, 1e-12);
  // And back to the points of a route.
  const auto points = toPoints(msg);
  ASSERT_EQ(points.size(), msg.poses.size());
  EXPECT_NEAR(points.back().y(), 1.0, 1e-12);
}

}  // namespace
}  // namespace nav_tangent
