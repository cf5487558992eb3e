#include "nav_kalman/triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace nav_kalman {
namespace {

std::vector<MatchedObservation> observe(const Eigen::Vector3d& pose, const Mount& mount,
                                        const std::vector<Eigen::Vector2d>& reflectors,
                                        double range_pct, double bearing_deg, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  const Eigen::Vector2d ps(pose.x() + c * mount.x_m - s * mount.y_m,
                           pose.y() + s * mount.x_m + c * mount.y_m);
  std::vector<MatchedObservation> out;
  for (const auto& m : reflectors) {
    const Eigen::Vector2d d = m - ps;
    MatchedObservation o;
    o.reflector = m;
    o.range_m = d.norm() * (1.0 + range_pct / 100.0 * unit(rng));
    o.bearing_rad = wrapPi(std::atan2(d.y(), d.x()) - pose.z() - mount.yaw_rad) +
                    bearing_deg * M_PI / 180 * unit(rng);
    out.push_back(o);
  }
  return out;
}

const std::vector<Eigen::Vector2d> kRoom{{0, 1},   {0, 3},   {0, 5},   {2.5, 5.5},
                                         {5, 4.5}, {5, 2.5}, {5, 0.5}, {2, 0}};

TEST(Triangulation, ExactObservationsGiveTheExactPose) {
  const Mount mount{0.1, 0.02, 0.3};
  for (const Eigen::Vector3d& pose :
       {Eigen::Vector3d(2.55, 0.95, 1.64), Eigen::Vector3d(1.0, 4.0, -2.9),
        Eigen::Vector3d(4.0, 2.0, 0.0)}) {
    const auto r =
        triangulate(observe(pose, mount, kRoom, 0.0, 0.0, 1), mount, 0.017, 0.002, 0.0017);
    ASSERT_TRUE(r.has_value());
    EXPECT_NEAR((r->pose.head<2>() - pose.head<2>()).norm(), 0.0, 1e-8);
    EXPECT_NEAR(wrapPi(r->pose.z() - pose.z()), 0.0, 1e-9);
    EXPECT_LT(r->rms_normalized, 1e-6);
  }
}

TEST(Triangulation, NoisyObservationsStayClose) {
  const Mount mount;
  const Eigen::Vector3d pose(2.55, 0.95, 1.64);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto r =
        triangulate(observe(pose, mount, kRoom, 3.0, 0.1, seed), mount, 0.017, 0.002, 0.0017);
    ASSERT_TRUE(r.has_value()) << seed;
    EXPECT_LT((r->pose.head<2>() - pose.head<2>()).norm(), 0.02) << seed;
    EXPECT_LT(std::abs(wrapPi(r->pose.z() - pose.z())), 0.01) << seed;
    EXPECT_LT(r->rms_normalized, 2.0);
  }
}

TEST(Triangulation, NeedsThreeReflectors) {
  const Mount mount;
  auto obs = observe({2, 2, 0}, mount, kRoom, 0.0, 0.0, 1);
  obs.resize(2);
  EXPECT_FALSE(triangulate(obs, mount, 0.017, 0.002, 0.0017).has_value());
}

TEST(Triangulation, AWrongReflectorShowsInTheResidual) {
  const Mount mount;
  auto obs = observe({2, 2, 0.5}, mount, kRoom, 0.0, 0.0, 1);
  obs[3].reflector += Eigen::Vector2d(0.5, 0.0);  // mislabelled
  const auto r = triangulate(obs, mount, 0.017, 0.002, 0.0017);
  ASSERT_TRUE(r.has_value());
  EXPECT_GT(r->rms_normalized, 4.0);
}

}  // namespace
}  // namespace nav_kalman
