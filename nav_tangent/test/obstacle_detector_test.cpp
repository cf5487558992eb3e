// The obstacle detector on synthetic laser scans and sonar echoes, ray-cast from a small
// world (a room and round obstacles, synthetic_sensors.h) independent of the simulator.
#include "nav_tangent/obstacle_detector.h"

#include "synthetic_sensors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace nav_tangent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using TestWorld = synthetic::SensorWorld;

DetectorOptions roomOptions(const TestWorld& w) {
  DetectorOptions o;
  o.has_room = true;
  o.room_x_max_m = w.x_max;
  o.room_y_max_m = w.y_max;
  return o;
}

TEST(FitCircle, RecoversAnArcExactly) {
  const Circle truth{{2.0, 3.0}, 0.25};
  std::vector<RangeConstraint> data;
  for (int i = 0; i < 10; ++i) {
    const double a = -2.5 + 0.12 * i;  // 62 degrees of arc
    data.push_back(
        {truth.center + truth.radius * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.0, 0.01});
  }
  DetectorOptions o;
  o.prior_radius_sigma_m = 100.0;  // no pull towards the prior radius
  // From a guess on the convex side short of the centre (as the detector makes one).
  auto fit = fitCircle(data, Circle{{1.9, 2.9}, 0.12}, o);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->center.x(), 2.0, 1e-4);
  EXPECT_NEAR(fit->center.y(), 3.0, 1e-4);
  EXPECT_NEAR(fit->radius, 0.25, 1e-4);
  // The default prior (0.20 m) pulls a short arc's radius a little, not more than 1 cm.
  fit = fitCircle(data, Circle{{1.9, 2.9}, 0.12}, DetectorOptions{});
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->radius, 0.25, 0.01);
  EXPECT_LT((fit->center - truth.center).norm(), 0.01);
}

TEST(FitCircle, TriangulatesSonarRanges) {
  // Echo ranges from three transducer positions: |c - s| = r + rho.
  const Circle truth{{2.0, 2.0}, 0.2};
  std::vector<RangeConstraint> data;
  for (const Eigen::Vector2d& s : {Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.5, 0.8),
                                   Eigen::Vector2d(2.4, 1.0), Eigen::Vector2d(2.9, 1.3)}) {
    data.push_back({s, (truth.center - s).norm() - truth.radius, 0.03});
  }
  DetectorOptions o;
  o.prior_radius_m = 0.2;
  const auto fit = fitCircle(data, Circle{{2.2, 2.1}, 0.2}, o);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->center - truth.center).norm(), 0.01);
}

TEST(FitCircle, NeedsTwoConstraints) {
  DetectorOptions o;
  EXPECT_FALSE(fitCircle({}, Circle{{0, 0}, 0.2}, o));
  EXPECT_FALSE(fitCircle({{{1, 1}, 0.0, 0.01}}, Circle{{0, 0}, 0.2}, o));
}

TEST(FitCircle, KeepsTheRadiusWithinBounds) {
  // Points on a straight line: the best circle is infinitely large.
  std::vector<RangeConstraint> data;
  data.reserve(20);
  for (int i = 0; i < 20; ++i) data.push_back({{0.1 * i, 1.0}, 0.0, 0.01});
  DetectorOptions o;
  const auto fit = fitCircle(data, Circle{{1.0, 1.3}, 0.3}, o);
  ASSERT_TRUE(fit);
  EXPECT_LE(fit->radius, o.max_radius_m);
}

TEST(DetectorOptions, RejectsBadValues) {
  DetectorOptions o;
  EXPECT_NO_THROW(validate(o));
  o.min_cluster_points = 2;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = DetectorOptions{};
  o.max_radius_m = o.min_radius_m;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = DetectorOptions{};
  o.has_room = true;  // an empty room
  EXPECT_THROW(ObstacleDetector{o}, std::invalid_argument);
}

TEST(ObstacleDetector, FindsOneObstacleAndNotTheWalls) {
  TestWorld w;
  w.obstacles = {{{2.5, 3.0}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 5; ++k) d.addScan(w.scan({2.4, 0.5 + 0.05 * k, kPi / 2}, 0.1 * k, 0.01, k));
  const auto found = d.obstacles();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0]->circle.center - w.obstacles[0].center).norm(), 0.03);
  EXPECT_NEAR(found[0]->circle.radius, 0.2, 0.03);
  EXPECT_GT(d.stats().wall_hits, 0);
  EXPECT_EQ(d.tracks().size(), 1u);  // no track on a wall
}

TEST(ObstacleDetector, NeedsConfirmHitsBeforeReporting) {
  TestWorld w;
  w.obstacles = {{{2.5, 3.0}, 0.2}};
  DetectorOptions o = roomOptions(w);
  o.confirm_hits = 3;
  ObstacleDetector d(o);
  d.addScan(w.scan({2.4, 0.5, kPi / 2}, 0.0));
  d.addScan(w.scan({2.4, 0.55, kPi / 2}, 0.1));
  EXPECT_TRUE(d.obstacles().empty());
  EXPECT_FALSE(d.takeChanged());
  d.addScan(w.scan({2.4, 0.6, kPi / 2}, 0.2));
  EXPECT_EQ(d.obstacles().size(), 1u);
  EXPECT_TRUE(d.takeChanged());
  EXPECT_FALSE(d.takeChanged());  // once per change
}

TEST(ObstacleDetector, ViewsAlongTheRoutePinTheCircleDown) {
  // Driving past, the fit sharpens to millimetres although each scan sees one side only.
  TestWorld w;
  w.obstacles = {{{2.1, 3.45}, 0.2}, {{2.8, 2.25}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 60; ++k) {
    d.addScan(w.scan({3.3, 0.4 + 0.05 * k, kPi / 2 + 0.3}, 0.1 * k, 0.01, k));
  }
  const auto found = d.obstacles();
  ASSERT_EQ(found.size(), 2u);
  for (const auto& truth : w.obstacles) {
    double best = kInf;
    const Track* match = nullptr;
    for (const auto* t : found) {
      const double e = (t->circle.center - truth.center).norm();
      if (e < best) {
        best = e;
        match = t;
      }
    }
    ASSERT_NE(match, nullptr);
    EXPECT_LT(best, 0.01);
    EXPECT_NEAR(match->circle.radius, truth.radius, 0.01);
  }
  EXPECT_NE(found[0]->id, found[1]->id);
}

// Mean centre error (m) over `seeds` drives past a small obstacle seen only from 4.5 to
// 6 m on one side (as the large room's obstacle 11 is), 75 scans a second at 0.5 m/s,
// 1 cm laser noise; the constraints the track keeps go to *constraints.
double farOneSidedError(double merge_distance_m, int seeds, size_t* constraints) {
  TestWorld w;
  w.x_max = 12.0;
  w.y_max = 8.0;
  const Circle truth{{6.0, 5.0}, 0.14};
  w.obstacles = {truth};
  DetectorOptions o = roomOptions(w);
  o.merge_distance_m = merge_distance_m;
  double sum = 0.0;
  *constraints = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    ObstacleDetector d(o);
    for (int k = 0; k < 225; ++k) {  // 1.5 m along y = 0.7, looking along +x then turning
      const double x = 2.5 + 0.5 * k / 75.0;
      d.addScan(w.scan({x, 0.7, 0.9}, k / 75.0, 0.01, static_cast<unsigned>(1000 * seed + k)));
    }
    const auto found = d.obstacles();
    EXPECT_EQ(found.size(), 1u) << "seed " << seed;
    if (found.size() != 1) return kInf;
    sum += (found[0]->circle.center - truth.center).norm();
    *constraints = std::max(*constraints, found[0]->constraints.size());
  }
  return sum / seeds;
}

TEST(ObstacleDetector, HitsBetweenKeptViewsAverageIntoThem) {
  // A far, one-sided view leaves a bigger circle further away almost as good as the true
  // one; the scans between kept views (every min_view_spacing_m) carry most of the data.
  // Averaged in (merge_distance_m), they cut the error by more than a quarter without
  // keeping more constraints.
  size_t kept_dropped = 0, kept_merged = 0;
  const double dropped = farOneSidedError(0.0, 40, &kept_dropped);
  const double merged = farOneSidedError(0.02, 40, &kept_merged);
  std::printf("mean centre error %.1f mm (hits between views dropped) -> %.1f mm (merged)\n",
              1e3 * dropped, 1e3 * merged);
  EXPECT_LT(merged, 0.75 * dropped);  // measured 23.7 -> 15.2 mm
  EXPECT_LE(kept_merged, kept_dropped);
}

TEST(ObstacleDetector, ForgetsAnObstacleThatIsGoneButNotOneHidden) {
  TestWorld w;
  w.obstacles = {{{2.5, 2.0}, 0.2}, {{2.5, 3.5}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  // Seen from the side, both visible.
  for (int k = 0; k < 5; ++k) d.addScan(w.scan({0.5, 2.75 + 0.02 * k, 0.0}, 0.1 * k));
  ASSERT_EQ(d.obstacles().size(), 2u);
  // From below, the far one is hidden behind the near one.
  for (int k = 0; k < 20; ++k) d.addScan(w.scan({2.5, 0.5, kPi / 2}, 1.0 + 0.1 * k));
  EXPECT_EQ(d.obstacles().size(), 2u);
  // The near one is taken away: the beam now goes on past where it was.
  const auto gone = w.obstacles[0].center;
  w.obstacles.erase(w.obstacles.begin());
  for (int k = 0; k < 20; ++k) d.addScan(w.scan({2.5, 0.5, kPi / 2}, 3.0 + 0.1 * k));
  const auto left = d.obstacles();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_GT((left[0]->circle.center - gone).norm(), 1.0);
  EXPECT_GE(d.stats().tracks_forgotten, 1);
}

TEST(ObstacleDetector, SonarRingAloneFindsAnObstacle) {
  // No laser: a 12-transducer ring driving past triangulates the obstacle.
  TestWorld w;
  w.obstacles = {{{2.5, 2.5}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 30; ++k) {
    const double x = 1.2 + 0.05 * k, y = 1.8, yaw = 0.0;
    for (int i = 0; i < 12; ++i) {
      const double a = -kPi / 2 + kPi * (i + 0.5) / 12;
      d.addSonar(
          w.sonar({x + 0.2 * std::cos(yaw + a), y + 0.2 * std::sin(yaw + a), yaw + a}, 0.1 * k));
    }
  }
  const auto found = d.obstacles();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_LT((found[0]->circle.center - w.obstacles[0].center).norm(), 0.05);
  EXPECT_FALSE(found[0]->from_laser);
}

TEST(ObstacleDetector, SonarWallEchoIsNoObstacle) {
  TestWorld w;  // empty room
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 20; ++k) d.addSonar(w.sonar({4.0, 2.5, 0.0}, 0.1 * k));  // wall 1 m ahead
  EXPECT_TRUE(d.tracks().empty());
}

TEST(ObstacleDetector, BadInputIsRefusedAndChangesNothing) {
  TestWorld w;
  w.obstacles = {{{2.5, 3.0}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 4; ++k) d.addScan(w.scan({2.4, 0.5, kPi / 2}, 0.1 * k));
  ASSERT_EQ(d.obstacles().size(), 1u);
  const Circle before = d.obstacles()[0]->circle;
  LaserScanInput bad = w.scan({std::nan(""), 0.5, kPi / 2}, 1.0);
  EXPECT_FALSE(d.addScan(bad));
  bad = w.scan({2.4, 0.5, kPi / 2}, 1.0);
  bad.angle_increment_rad = 0.0;
  EXPECT_FALSE(d.addScan(bad));
  SonarInput s = w.sonar({2.4, 0.5, kPi / 2}, 1.0);
  s.range_m = std::nan("");
  EXPECT_FALSE(d.addSonar(s));
  EXPECT_EQ(d.stats().bad_inputs, 3);
  ASSERT_EQ(d.obstacles().size(), 1u);
  EXPECT_EQ(d.obstacles()[0]->circle.center, before.center);
}

TEST(ObstacleDetector, RepublishesOnlyWhenACircleMoves) {
  TestWorld w;
  w.obstacles = {{{2.5, 3.0}, 0.2}};
  ObstacleDetector d(roomOptions(w));
  for (int k = 0; k < 4; ++k) d.addScan(w.scan({2.5, 0.5, kPi / 2}, 0.1 * k));
  EXPECT_TRUE(d.takeChanged());
  // The same view again and again: the estimate stays put.
  for (int k = 0; k < 10; ++k) d.addScan(w.scan({2.5, 0.5, kPi / 2}, 1.0 + 0.1 * k));
  EXPECT_FALSE(d.takeChanged());
  // The obstacle moves by 5 cm: seen, refitted, published again.
  w.obstacles[0].center.x() += 0.05;
  for (int k = 0; k < 10; ++k) d.addScan(w.scan({2.5, 0.5 + 0.06 * k, kPi / 2}, 2.0 + 0.1 * k));
  EXPECT_TRUE(d.takeChanged());
}

}  // namespace
}  // namespace nav_tangent
