#include "nav_kalman/constellation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace nav_kalman {
namespace {

using nav_world::kPi;
using nav_world::wrapPi;

/// The Fig. 9 room's reflectors (nav_world/worlds/fig9.yaml).
const std::map<int, Eigen::Vector2d> kFig9{{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {0.0, 5.0}},
                                           {4, {2.5, 5.5}}, {5, {5.0, 4.5}}, {6, {5.0, 2.5}},
                                           {7, {5.0, 0.5}}, {8, {2.0, 0.0}}};
const Mount kMount{0.05, 0.0, 0.0};

/// What the device reports from `base` (base_link in map): every reflector within
/// max_range, range noise uniform +- 3 %, bearing +- 0.1 deg, ids dropped; `truth` gets
/// the id of each observation.
std::vector<RangeBearing> observe(const std::map<int, Eigen::Vector2d>& map,
                                  const Eigen::Vector3d& base, std::mt19937& rng,
                                  std::vector<int>* truth, double max_range = 28.0) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double c = std::cos(base(2)), s = std::sin(base(2));
  const Eigen::Vector2d sensor(base.x() + c * kMount.x_m - s * kMount.y_m,
                               base.y() + s * kMount.x_m + c * kMount.y_m);
  std::vector<RangeBearing> out;
  for (const auto& [id, m] : map) {
    const Eigen::Vector2d d = m - sensor;
    if (d.norm() > max_range) continue;
    RangeBearing o;
    o.range_m = d.norm() * (1.0 + 0.03 * unit(rng));
    o.bearing_rad =
        wrapPi(std::atan2(d.y(), d.x()) - base(2) - kMount.yaw_rad + 0.1 * kPi / 180.0 * unit(rng));
    out.push_back(o);
    truth->push_back(id);
  }
  // The device reports in bearing order, not in map order.
  std::vector<size_t> order(out.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<RangeBearing> shuffled;
  std::vector<int> ids;
  for (size_t i : order) {
    shuffled.push_back(out[i]);
    ids.push_back((*truth)[i]);
  }
  *truth = ids;
  return shuffled;
}

Eigen::Vector3d randomPose(std::mt19937& rng, double x0, double x1, double y0, double y1) {
  std::uniform_real_distribution<double> x(x0, x1), y(y0, y1), yaw(-kPi, kPi);
  return {x(rng), y(rng), yaw(rng)};
}

TEST(Constellation, FindsThePoseFromUnlabelledReflectorsAlone) {
  const ConstellationMatcher matcher(kFig9, kMount, ConstellationOptions{});
  std::mt19937 rng(7);
  double worst_m = 0.0, worst_deg = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d truth = randomPose(rng, 0.5, 4.5, 0.5, 5.0);
    std::vector<int> ids;
    const auto obs = observe(kFig9, truth, rng, &ids);
    const GlobalMatch g = matcher.match(obs);
    ASSERT_TRUE(g.unique()) << "trial " << trial << ": " << g.candidates.size()
                            << " candidates, ambiguous " << g.ambiguous;
    const PoseCandidate& c = g.candidates.front();
    EXPECT_EQ(c.explained, static_cast<int>(obs.size()));
    EXPECT_EQ(c.ids, ids) << "trial " << trial;
    worst_m = std::max(worst_m, (c.pose.head<2>() - truth.head<2>()).norm());
    worst_deg = std::max(worst_deg, std::abs(wrapPi(c.pose(2) - truth(2))) * 180.0 / kPi);
  }
  std::cout << "worst of 100 poses: " << worst_m * 1000.0 << " mm, " << worst_deg << " deg"
            << std::endl;
  EXPECT_LT(worst_m, 0.03);
  EXPECT_LT(worst_deg, 0.5);
}

TEST(Constellation, AReflectionThatIsNotInTheMapIsLeftUnexplained) {
  const ConstellationMatcher matcher(kFig9, kMount, ConstellationOptions{});
  std::mt19937 rng(11);
  const Eigen::Vector3d truth(2.5, 2.0, 0.7);
  std::vector<int> ids;
  auto obs = observe(kFig9, truth, rng, &ids);
  obs.push_back({1.3, 0.4});  // a shiny door frame
  ids.push_back(-1);
  const GlobalMatch g = matcher.match(obs);
  ASSERT_TRUE(g.unique());
  EXPECT_EQ(g.candidates.front().explained, static_cast<int>(obs.size()) - 1);
  EXPECT_EQ(g.candidates.front().ids, ids);
  EXPECT_LT((g.candidates.front().pose.head<2>() - truth.head<2>()).norm(), 0.03);
}

TEST(Constellation, ASymmetricRoomIsReportedAmbiguousNotGuessed) {
  // A 6 x 4 m rectangle with its reflectors at places mirrored through the centre: every
  // view has a twin turned by 180 degrees that sees exactly the same.
  const std::map<int, Eigen::Vector2d> symmetric{{1, {0.0, 1.0}}, {2, {6.0, 3.0}}, {3, {2.0, 0.0}},
                                                 {4, {4.0, 4.0}}, {5, {0.0, 3.5}}, {6, {6.0, 0.5}},
                                                 {7, {5.0, 0.0}}, {8, {1.0, 4.0}}};
  const ConstellationMatcher matcher(symmetric, kMount, ConstellationOptions{});
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d truth = randomPose(rng, 0.8, 5.2, 0.8, 3.2);
    std::vector<int> ids;
    const GlobalMatch g = matcher.match(observe(symmetric, truth, rng, &ids));
    ASSERT_GE(g.candidates.size(), 2u);
    EXPECT_TRUE(g.ambiguous) << "trial " << trial;
    EXPECT_FALSE(g.unique());
    // The truth and its twin are the two best.
    // (turned by pi about the centre, the head's mount turns with the robot)
    const Eigen::Vector3d twin(6.0 - truth.x(), 4.0 - truth.y(), wrapPi(truth(2) + kPi));
    bool has_truth = false, has_twin = false;
    for (size_t k = 0; k < 2; ++k) {
      const auto& p = g.candidates[k].pose;
      has_truth = has_truth || (p.head<2>() - truth.head<2>()).norm() < 0.05;
      has_twin = has_twin || (p.head<2>() - twin.head<2>()).norm() < 0.05;
    }
    EXPECT_TRUE(has_truth) << "trial " << trial;
    EXPECT_TRUE(has_twin) << "trial " << trial;
  }
}

TEST(Constellation, FortyReflectorsSixInView) {
  // A 30 x 20 m hall, 40 reflectors on the walls and pillars, the head seeing 6 at most.
  std::mt19937 layout(5);
  std::uniform_real_distribution<double> ux(0.0, 30.0), uy(0.0, 20.0);
  std::map<int, Eigen::Vector2d> hall;
  for (int id = 1; id <= 40; ++id) hall[id] = Eigen::Vector2d(ux(layout), uy(layout));
  const ConstellationMatcher matcher(hall, kMount, ConstellationOptions{});
  std::mt19937 rng(9);
  int unique = 0, wrong = 0, trials = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d truth = randomPose(rng, 2.0, 28.0, 2.0, 18.0);
    std::vector<int> ids;
    auto obs = observe(hall, truth, rng, &ids);
    // The six nearest: what a head in a cluttered hall sees.
    std::vector<size_t> order(obs.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return obs[a].range_m < obs[b].range_m; });
    std::vector<RangeBearing> six;
    for (size_t k = 0; k < 6; ++k) six.push_back(obs[order[k]]);
    const GlobalMatch g = matcher.match(six);
    ++trials;
    if (!g.unique()) continue;
    ++unique;
    if ((g.candidates.front().pose.head<2>() - truth.head<2>()).norm() > 0.1) ++wrong;
  }
  std::cout << unique << " of " << trials << " unique, " << wrong << " wrong" << std::endl;
  EXPECT_EQ(wrong, 0);            // never a confident wrong answer
  EXPECT_GE(unique, trials - 2);  // and almost always an answer
}

TEST(Constellation, TooFewReflectorsGiveNoCandidate) {
  const ConstellationMatcher matcher(kFig9, kMount, ConstellationOptions{});
  std::mt19937 rng(1);
  std::vector<int> ids;
  auto obs = observe(kFig9, {2.0, 2.0, 0.0}, rng, &ids);
  obs.resize(2);
  EXPECT_TRUE(matcher.match(obs).candidates.empty());
  EXPECT_TRUE(matcher.match({}).candidates.empty());
  EXPECT_TRUE(matcher.match({{NAN, 0.0}, {1.0, 0.0}, {2.0, 1.0}}).candidates.empty());
}

TEST(Constellation, OptionsAreValidated) {
  ConstellationOptions o;
  o.min_explained = 2;
  EXPECT_THROW(ConstellationMatcher(kFig9, kMount, o), nav_world::ConfigError);
  o = ConstellationOptions{};
  o.gate_sigmas = 0.0;
  EXPECT_THROW(ConstellationMatcher(kFig9, kMount, o), nav_world::ConfigError);
  EXPECT_THROW(ConstellationMatcher({{1, {NAN, 0.0}}}, kMount, ConstellationOptions{}),
               nav_world::ConfigError);
}

}  // namespace
}  // namespace nav_kalman
