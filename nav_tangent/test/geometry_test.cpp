#include "nav_tangent/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace nav_tangent {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

TEST(Geometry, DirectedTangentInvariantsOnRandomCircles) {
  const unsigned seed = 12345;
  std::cout << "seed " << seed << std::endl;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> rad(0.05, 1.5);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d c1(pos(rng), pos(rng));
    const Eigen::Vector2d c2(pos(rng), pos(rng));
    const double r1 = rad(rng);
    const double r2 = rad(rng);
    const double d = (c2 - c1).norm();
    for (int s1 : {1, -1}) {
      for (int s2 : {1, -1}) {
        const auto t = directedTangent(c1, r1, s1, c2, r2, s2);
        const bool should_exist = s1 == s2 ? d > std::abs(r1 - r2) : d > r1 + r2;
        ASSERT_EQ(t.has_value(), should_exist) << "trial " << trial;
        if (!t) continue;
        ++checked;
        // Tangent points lie on their circles.
        EXPECT_NEAR((t->from - c1).norm(), r1, 1e-9);
        EXPECT_NEAR((t->to - c2).norm(), r2, 1e-9);
        // The tangent is perpendicular to both radii.
        const Eigen::Vector2d u = (t->to - t->from).normalized();
        EXPECT_NEAR(u.dot((t->from - c1).normalized()), 0.0, 1e-9);
        EXPECT_NEAR(u.dot((t->to - c2).normalized()), 0.0, 1e-9);
        // Orientation: circle i on the left of travel when s_i = +1.
        EXPECT_GT(s1 * cross(u, c1 - t->from), 0.0);
        EXPECT_GT(s2 * cross(u, c2 - t->to), 0.0);
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

TEST(Geometry, TangentPointsFromAPoint) {
  const Circle c{{0.0, 0.0}, 1.0};
  const Eigen::Vector2d p(2.0, 0.0);
  const auto t = tangentPoints(p, c);
  ASSERT_TRUE(t.has_value());
  for (const auto& q : {t->first, t->second}) {
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    EXPECT_NEAR((q - p).dot(q), 0.0, 1e-12);
    // Closed form: the tangent point at angle acos(r/d) from the centre line.
    EXPECT_NEAR(q.x(), 0.5, 1e-12);
    EXPECT_NEAR(std::abs(q.y()), std::sqrt(0.75), 1e-12);
  }
  // Counter-clockwise arrival from (2, 0) passes above the circle, keeping it on the left.
  EXPECT_GT(t->first.y(), 0.0);
  EXPECT_FALSE(tangentPoints({0.5, 0.0}, c).has_value());
  // On the boundary both tangent points are the point itself.
  const auto on = tangentPoints({1.0, 0.0}, c);
  ASSERT_TRUE(on.has_value());
  EXPECT_NEAR((on->first - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(Geometry, SegmentClearanceAtTheThreshold) {
  const Circle c{{0.0, 1.0}, 1.0};
  // The segment y = 0 touches the circle: not entering.
  EXPECT_FALSE(segmentEntersCircle({-2.0, 0.0}, {2.0, 0.0}, c, 1e-9));
  EXPECT_TRUE(segmentEntersCircle({-2.0, 1e-6}, {2.0, 1e-6}, c, 1e-9));
  EXPECT_FALSE(segmentEntersCircle({-2.0, -1e-6}, {2.0, -1e-6}, c, 1e-9));
  // Ending just short of the circle.
  EXPECT_FALSE(segmentEntersCircle({-3.0, 1.0}, {-1.0 - 1e-6, 1.0}, c, 1e-9));
  EXPECT_TRUE(segmentEntersCircle({-3.0, 1.0}, {-1.0 + 1e-6, 1.0}, c, 1e-9));
  EXPECT_NEAR(pointSegmentDistance({0.0, 1.0}, {-2.0, 0.0}, {2.0, 0.0}), 1.0, 1e-15);
  EXPECT_NEAR(pointSegmentDistance({3.0, 0.0}, {-2.0, 0.0}, {2.0, 0.0}), 1.0, 1e-15);
}

TEST(Geometry, SweepFollowsOrientation) {
  EXPECT_NEAR(sweepBetween(0.0, kPi / 2, 1), kPi / 2, 1e-15);
  EXPECT_NEAR(sweepBetween(0.0, kPi / 2, -1), 3 * kPi / 2, 1e-15);
  EXPECT_NEAR(sweepBetween(3.0, -3.0, 1), kTwoPi - 6.0, 1e-12);
  EXPECT_NEAR(wrapTwoPi(-0.5), kTwoPi - 0.5, 1e-15);
}

TEST(Geometry, BoundaryInsideAnotherCircle) {
  const Circle a{{0.0, 0.0}, 1.0};
  // Crossing circles: the crossing points of unit circles 1 apart are at +-60 deg.
  const auto i = boundaryInside(a, Circle{{1.0, 0.0}, 1.0});
  ASSERT_TRUE(i.has_value());
  EXPECT_NEAR(i->center_rad, 0.0, 1e-12);
  EXPECT_NEAR(i->half_width_rad, kPi / 3, 1e-12);
  EXPECT_FALSE(boundaryInside(a, Circle{{3.0, 0.0}, 1.0}).has_value());  // apart
  EXPECT_FALSE(boundaryInside(a, Circle{{0.1, 0.0}, 0.5}).has_value());  // inside a
  EXPECT_NEAR(boundaryInside(a, Circle{{0.1, 0.0}, 2.0})->half_width_rad, kPi, 0.0);

  const AngularInterval around_zero{0.0, 0.5};
  EXPECT_TRUE(arcOverlaps(-1.0, 2.0, around_zero, 1e-9));    // runs through it
  EXPECT_FALSE(arcOverlaps(1.0, 2.0, around_zero, 1e-9));    // ccw 1 .. 3 rad
  EXPECT_TRUE(arcOverlaps(1.0, -0.6, around_zero, 1e-9));    // cw 1 .. 0.4 rad
  EXPECT_FALSE(arcOverlaps(1.0, -0.49, around_zero, 1e-9));  // cw 1 .. 0.51 rad
  EXPECT_TRUE(arcOverlaps(3.0, 3.5, around_zero, 1e-9));     // wraps past 2 pi
  EXPECT_TRUE(arcOverlaps(0.2, 0.0, around_zero, 1e-9));     // a point inside
}

}  // namespace
}  // namespace nav_tangent
