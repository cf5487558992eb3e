// minimumTime against closed forms (b = 0.5 m, wheels at most 0.5 m/s and 0.5 m/s^2): a
// line with and without a cruise, an arc at the wheel-limited speed, a corner as a stop
// and a turn on the spot, a line into a tangent arc (braking ahead of it, no stop), and
// the same paths given only by their 2 cm points.
#include "nav_tangent/time_limit.h"

#include <gtest/gtest.h>
#include <nav_world/common.h>

#include <cmath>

namespace nav_tangent {
namespace {

using Eigen::Vector2d;
using nav_world::kPi;

MotionLimits limits() {
  MotionLimits l;
  l.wheel_base_m = 0.5;
  l.max_wheel_speed_mps = 0.5;
  l.max_wheel_accel_mps2 = 0.5;
  return l;
}

Path pathOf(std::initializer_list<Segment> segments) {
  Path p;
  p.segments = segments;
  return p;
}

constexpr double kTol = 0.01;  // s: the 2 mm profile step

TEST(TimeLimit, ALineWithACruise) {
  // 1 s to 0.5 m/s over 0.25 m, 1.5 m at 0.5 m/s (3 s), 1 s to rest.
  EXPECT_NEAR(minimumTime(pathOf({Segment::line({0, 0}, {2, 0})}), limits()), 5.0, kTol);
}

TEST(TimeLimit, AShortLineIsATriangle) {
  // Never at full speed: t = 2 sqrt(L / a).
  EXPECT_NEAR(minimumTime(pathOf({Segment::line({0, 0}, {0.2, 0})}), limits()),
              2.0 * std::sqrt(0.2 / 0.5), kTol);
}

TEST(TimeLimit, AnArcRunsAtTheOuterWheelsLimit) {
  // R = 1: the outer wheel at 1 + 0.5 / 2 = 1.25 times the centre: the centre at most 0.4
  // m/s and 0.4 m/s^2 (0.2 m and 1 s to speed, the same to rest).
  const double len = kPi;
  const double expected = 2.0 * 1.0 + (len - 0.4) / 0.4;
  EXPECT_NEAR(minimumTime(pathOf({Segment::arc({0, 0}, 1.0, 0.0, kPi)}), limits()), expected, kTol);
  // Clockwise the same.
  EXPECT_NEAR(minimumTime(pathOf({Segment::arc({0, 0}, 1.0, 0.0, -kPi)}), limits()), expected,
              kTol);
}

TEST(TimeLimit, TurnOnTheSpot) {
  // omega <= 2 v / b = 2 rad/s, its rate <= 2 rad/s^2: pi/2 is a triangle, 3 rad cruises.
  EXPECT_NEAR(turnInPlaceTime(kPi / 2, limits()), 2.0 * std::sqrt(kPi / 4), 1e-12);
  EXPECT_NEAR(turnInPlaceTime(-3.0, limits()), 3.0 / 2.0 + 1.0, 1e-12);
  EXPECT_EQ(turnInPlaceTime(0.0, limits()), 0.0);
}

TEST(TimeLimit, ACornerIsAStopAndATurn) {
  const Path p = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, {2, 2})});
  const double expected = 5.0 + turnInPlaceTime(kPi / 2, limits()) + 5.0;
  EXPECT_NEAR(minimumTime(p, limits()), expected, kTol);
}

TEST(TimeLimit, ALineIntoATangentArcBrakesAheadOfItWithoutStopping) {
  // Line 2 m, then a quarter circle R = 1 turning left: 1 s to 0.5 m/s (0.25 m), braking
  // to the arc's 0.4 m/s over 0.09 m (0.2 s), the rest of the line (1.66 m) at 0.5 m/s;
  // on the arc 0.4 m/s and 1 s to rest over its last 0.2 m.
  const Path p =
      pathOf({Segment::line({0, 0}, {2, 0}), Segment::arc({2, 1}, 1.0, -kPi / 2, kPi / 2)});
  const double expected = 1.0 + 1.66 / 0.5 + 0.2 + (kPi / 2 - 0.2) / 0.4 + 1.0;
  EXPECT_NEAR(minimumTime(p, limits()), expected, kTol);
}

TEST(TimeLimit, ThePointsOfAPathGiveItsTime) {
  const Path corner = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, {2, 2})});
  const Path bend =
      pathOf({Segment::line({0, 0}, {2, 0}), Segment::arc({2, 1}, 1.0, -kPi / 2, kPi / 2),
              Segment::arc({4, 1}, 1.0, kPi, -kPi / 2), Segment::line({4, 2}, {5, 2})});
  for (const Path* p : {&corner, &bend}) {
    const double exact = minimumTime(*p, limits());
    EXPECT_NEAR(minimumTime(p->sample(0.02), limits()), exact, 0.01 * exact);
  }
}

TEST(TimeLimit, TheSpeedProfileAlongPoints) {
  const Path p =
      pathOf({Segment::line({0, 0}, {2, 0}), Segment::arc({2, 1}, 1.0, -kPi / 2, kPi / 2),
              Segment::line({3, 1}, {3, 3})});
  const auto profile = speedProfile(p.sample(0.02), limits());
  ASSERT_GT(profile.size(), 100U);
  EXPECT_EQ(profile.front().speed_mps, 0.0);
  EXPECT_EQ(profile.back().speed_mps, 0.0);
  for (const auto& q : profile) {
    if (q.s_m > 0.5 && q.s_m < 1.8) {  // the line
      EXPECT_NEAR(q.speed_mps, 0.5, 1e-9) << q.s_m;
    }
    if (q.s_m > 2.1 && q.s_m < 3.4) {  // the arc: R = 1, left, the centre at 0.4 m/s
      EXPECT_NEAR(q.speed_mps, 0.4, 1e-9) << q.s_m;
      EXPECT_NEAR(q.curvature_radpm, 1.0, 0.01) << q.s_m;
    }
    EXPECT_LE(q.speed_mps, std::sqrt(2.0 * 0.5 * q.s_m) + 1e-9);  // from rest at 0.5 m/s^2
    EXPECT_EQ(q.turn_rad, 0.0);
  }
}

TEST(TimeLimit, TheProfileStopsAtCornersAndMayStartMoving) {
  const Path p = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, {2, -2})});
  const auto profile = speedProfile(p.sample(0.02), limits(), 0.2, 0.3);
  EXPECT_DOUBLE_EQ(profile.front().speed_mps, 0.3);
  int corners = 0;
  for (const auto& q : profile) {
    if (q.turn_rad == 0.0) continue;
    ++corners;
    EXPECT_NEAR(q.s_m, 2.0, 1e-9);
    EXPECT_NEAR(q.turn_rad, -kPi / 2, 1e-9);  // clockwise
    EXPECT_EQ(q.speed_mps, 0.0);
  }
  EXPECT_EQ(corners, 1);
}

TEST(TimeLimit, TheBrakingEnvelopeDoesNotSpeedUpFromStops) {
  const Path p = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, {2, -2})});
  const auto envelope = speedProfile(p.sample(0.02), limits(), 0.2, 0.5, false);
  for (const auto& q : envelope) {
    const double to_stop = std::max(0.0, q.s_m <= 2.0 + 1e-9 ? 2.0 - q.s_m : 4.0 - q.s_m);
    // Full speed right after the corner, braking at the limit into the corner and the end.
    EXPECT_NEAR(q.speed_mps, std::min(0.5, std::sqrt(2.0 * 0.5 * to_stop)), 1e-9) << q.s_m;
  }
}

TEST(TimeLimit, TwoCornersCloseTogether) {
  // A 1 cm leg between two corners (as a replan can leave): rest to rest over it takes
  // 2 sqrt(0.01 / 0.5) s, not forever.
  const Path p = pathOf({Segment::line({0, 0}, {1, 0}), Segment::line({1, 0}, {1, 0.01}),
                         Segment::line({1, 0.01}, {2, 0.01})});
  const double one_metre = 2.0 * 1.0 + 0.5 / 0.5;  // 0.25 m up, 0.5 m at 0.5 m/s, 0.25 m down
  const double expected =
      2.0 * one_metre + 2.0 * std::sqrt(0.01 / 0.5) + 2.0 * turnInPlaceTime(kPi / 2, limits());
  EXPECT_NEAR(minimumTime(p, limits()), expected, kTol);
  EXPECT_NEAR(minimumTime(p.sample(0.02), limits()), expected, 0.01 * expected);
}

TEST(TimeLimit, AJoinIsNoCornerUnlessItTurnsTheRobot) {
  // A replan joined while moving: the new plan 0.15 rad off the old one's direction (under
  // corner_rad 0.2: the robot steers onto it) is passed at full speed.
  const Vector2d bend(2.0 + 2.0 * std::cos(0.15), 2.0 * std::sin(0.15));
  const Path gentle = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, bend)});
  auto pts = gentle.sample(0.02);
  const size_t at = 100;  // (2, 0)
  ASSERT_NEAR((pts[at] - Vector2d(2, 0)).norm(), 0.0, 1e-12);
  const double joined = minimumTime(pts, limits(), 0.2, {at});
  EXPECT_NEAR(joined, 2.0 * 1.0 + 3.5 / 0.5, 0.01 * joined);  // 4 m: 0.25 m up and down
  // Without the join the same 0.15 rad at one point is a bend of radius 0.13 m: slower.
  EXPECT_GT(minimumTime(pts, limits(), 0.2), joined + 0.1);
  // A replan that came while the robot stood at a waypoint and turned it by 90 deg: the
  // turn on the spot is part of the executed plan.
  const Path square = pathOf({Segment::line({0, 0}, {2, 0}), Segment::line({2, 0}, {2, 2})});
  pts = square.sample(0.02);
  ASSERT_NEAR((pts[at] - Vector2d(2, 0)).norm(), 0.0, 1e-12);
  const double two_metres = 2.0 * 1.0 + 1.5 / 0.5;
  const double expected = 2.0 * two_metres + turnInPlaceTime(kPi / 2, limits());
  EXPECT_NEAR(minimumTime(pts, limits(), 0.2, {at}), expected, 0.01 * expected);
  // The same when the join is a chord of two points (the old plan's last, the new one's
  // first), as scenario metrics give it.
  EXPECT_NEAR(minimumTime(pts, limits(), 0.2, {at - 1, at}), expected, 0.01 * expected);
}

TEST(TimeLimit, EmptyAndDegeneratePaths) {
  EXPECT_EQ(minimumTime(Path{}, limits()), 0.0);
  EXPECT_EQ(minimumTime(std::vector<Vector2d>{{1, 1}, {1, 1}}, limits()), 0.0);
}

TEST(TimeLimit, LimitsAreChecked) {
  MotionLimits l = limits();
  l.max_wheel_accel_mps2 = 0.0;
  EXPECT_THROW(minimumTime(Path{}, l), nav_world::ConfigError);
  EXPECT_THROW(minimumTime(Path{}, limits(), 0.0), nav_world::ConfigError);
}

}  // namespace
}  // namespace nav_tangent
