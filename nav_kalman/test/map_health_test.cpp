// MapHealth's verdicts on synthetic placements: one reflector off is the map (moved, left
// out, kept out while out of sight, back when its placements are); every reflector off by
// the same amount is the pose, not the map (none marked); fewer than three are never left.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include <nav_world/common.h>

#include "nav_kalman/map_health.h"

namespace nav_kalman {
namespace {

const std::map<int, Eigen::Vector2d> kMap{{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {0.0, 5.0}},
                                          {4, {2.5, 5.5}}, {5, {5.0, 4.5}}, {6, {5.0, 2.5}},
                                          {7, {5.0, 0.5}}, {8, {2.0, 0.0}}};

/// Scans at 8 Hz from (2.5, 2.5) for `seconds`: each reflector in `visible` placed at its
/// map position plus `offset` (per id; default none), sigma 3 mm.
void feed(MapHealth* h, double* t, double seconds, const std::map<int, Eigen::Vector2d>& offset,
          const std::vector<int>& visible, const Eigen::Matrix3d& pose_cov) {
  for (double end = *t + seconds; *t < end; *t += 0.125) {
    std::vector<PlacedObservation> obs;
    for (int id : visible) {
      PlacedObservation o;
      o.sensor = {2.5, 2.5};
      const auto it = offset.find(id);
      o.position = kMap.at(id) + (it == offset.end() ? Eigen::Vector2d::Zero() : it->second);
      o.covariance = 9e-6 * Eigen::Matrix2d::Identity();
      obs.push_back(o);
    }
    h->addScan(*t, {2.5, 2.5, 0.0}, pose_cov, {2.5, 2.5}, obs);
  }
}

const std::vector<int> kAll{1, 2, 3, 4, 5, 6, 7, 8};

TEST(MapHealthCore, OneReflectorOffIsTheMapAndStaysOutWhileUnseen) {
  MapHealth h(MapHealthOptions{}, kMap);
  double t = 0.0;
  const Eigen::Matrix3d pose = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();
  feed(&h, &t, 10.0, {}, kAll, pose);
  EXPECT_TRUE(h.problems(t).empty());
  feed(&h, &t, 10.0, {{3, {0.03, -0.04}}}, kAll, pose);
  EXPECT_TRUE(h.excluded(3));
  // 10 s after the move, the 4 s window still holds e^-2.5 = 8 % of the placements before.
  EXPECT_NEAR(h.reflectors().at(3).offset.x(), 0.03 * (1.0 - std::exp(-2.5)), 5e-4);
  EXPECT_FALSE(h.excluded(4));
  // Out of sight for 5 s: reported missing, still left out.
  feed(&h, &t, 5.0, {}, {1, 2, 4, 5, 6, 7, 8}, pose);
  EXPECT_EQ(h.reflectors().at(3).state, ReflectorHealth::State::kMissing);
  EXPECT_TRUE(h.excluded(3));
  // Seen again where it moved to: still out; put back: in again.
  feed(&h, &t, 4.0, {{3, {0.03, -0.04}}}, kAll, pose);
  EXPECT_TRUE(h.excluded(3));
  feed(&h, &t, 20.0, {}, kAll, pose);
  EXPECT_FALSE(h.excluded(3));
  EXPECT_TRUE(h.problems(t).empty());
}

TEST(MapHealthCore, EveryReflectorOffAtOnceIsThePoseNotTheMap) {
  MapHealth h(MapHealthOptions{}, kMap);
  double t = 0.0;
  // A 2 cm bias of the estimate (its sigma 5 mm) shifts every placement alike.
  std::map<int, Eigen::Vector2d> all;
  for (int id : kAll) all[id] = {0.02, 0.0};
  feed(&h, &t, 20.0, all, kAll, Eigen::Vector3d(2.5e-5, 2.5e-5, 1e-6).asDiagonal());
  for (int id : kAll) EXPECT_FALSE(h.excluded(id)) << id;
  EXPECT_TRUE(h.problems(t).empty());
}

TEST(MapHealthCore, ThePosesSigmaCountsOnce) {
  // A 1.5 cm offset of one reflector with the pose's sigma 2 cm: not significant (however
  // many placements), so not marked; with a 1 mm pose sigma it is.
  for (double pose_sigma : {0.02, 0.001}) {
    MapHealth h(MapHealthOptions{}, kMap);
    double t = 0.0;
    const double v = pose_sigma * pose_sigma;
    feed(&h, &t, 20.0, {{5, {0.015, 0.0}}}, kAll, Eigen::Vector3d(v, v, 1e-8).asDiagonal());
    EXPECT_EQ(h.excluded(5), pose_sigma < 0.01) << pose_sigma;
  }
}

TEST(MapHealthCore, NeverFewerThanThreeLeft) {
  std::map<int, Eigen::Vector2d> small{{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {5.0, 4.5}}};
  MapHealth h(MapHealthOptions{}, small);
  std::vector<PlacedObservation> obs;
  for (double t = 0.0; t < 20.0; t += 0.125) {
    obs.clear();
    for (const auto& [id, p] : small) {
      PlacedObservation o;
      o.position = p + (id == 1 ? Eigen::Vector2d(0.05, 0.0) : Eigen::Vector2d::Zero());
      o.covariance = 9e-6 * Eigen::Matrix2d::Identity();
      obs.push_back(o);
    }
    h.addScan(t, {2.5, 2.5, 0.0}, 1e-6 * Eigen::Matrix3d::Identity(), {2.5, 2.5}, obs);
  }
  EXPECT_EQ(h.reflectors().at(1).state, ReflectorHealth::State::kMoved);  // reported
  EXPECT_FALSE(h.excluded(1));  // but three is the least a fix needs
  MapHealthOptions bad;
  bad.near_radius_m = 0.0;
  EXPECT_THROW(MapHealth(bad, small), nav_world::ConfigError);
}

}  // namespace
}  // namespace nav_kalman
