// Global localization from unlabelled reflectors (issue 19): start-up without a pose,
// recovery after a jump, a contradicted pose estimate, kidnaps, and symmetric layouts
// (ambiguity reported; after a jump, twins decided by the estimate, unconfirmed).
#include "nav_kalman/localizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "localizer_harness.h"
#include "small_sim.h"

namespace nav_kalman {
namespace {

using testing::Errors;
using testing::lastBadAfter;
using testing::optionsFor;
using testing::positionError;
using testing::run;
using testing::SmallSim;

/// Runs `seconds`; returns the time of the last tick >= 2 cm off after `from` (-1: none),
/// and counts ticks whose pose was > 10 cm off while the reported 3 sigma was < 10 cm
/// (from the second scan after `from`: before it, nothing can know).
double lastBadCountingOverconfident(SmallSim& sim, Localizer& loc, double seconds, double from,
                                    int* overconfident) {
  double last_bad = -1.0;
  run(sim, loc, seconds, 0.0, 0, {}, [&](const SmallSim::Tick& tick) {
    const double d = positionError(loc, tick);
    if (tick.wheels.t_s >= from && d >= 0.02) last_bad = tick.wheels.t_s;
    const StateMatrix P = loc.reportedCovariance();
    const double three_sigma = 3.0 * std::sqrt(std::max(P(0, 0), P(1, 1)));
    if (tick.wheels.t_s > from + 2.0 * sim.scan_period && d > 0.1 && three_sigma < 0.1)
      ++*overconfident;
  });
  return last_bad;
}

/// The first wheel-sample time at which the localizer has a pose (-1: never), running
/// `seconds` of scans from the start.
double firstPoseAt(SmallSim& sim, Localizer& loc, double seconds) {
  double first = -1.0;
  run(sim, loc, seconds - sim.t, 0.0, 0, {}, [&](const SmallSim::Tick& tick) {
    if (first < 0.0 && loc.initialized()) first = tick.wheels.t_s;
  });
  return first;
}

TEST(Localizer, StartsWithoutAPoseFromUnlabelledReflectors) {
  // A landmark-mode device without a layout: no ids, and nobody gives a pose.
  SmallSim sim;
  sim.labelled = false;
  Localizer loc(optionsFor(sim));
  const double first = firstPoseAt(sim, loc, 0.5);
  ASSERT_GT(first, 0.0) << loc.stats().last_problem;
  // The first scan ends at 0.125 s; its pose is there with the next wheel sample.
  EXPECT_LE(first, 0.125 + 0.02);
  EXPECT_GE(loc.stats().global_matches, 1);
  EXPECT_EQ(loc.stats().ambiguous_poses, 0);
  const Errors e = run(sim, loc, 20.0, 2.0);
  EXPECT_LT(e.rms_m, 0.005);
  EXPECT_LT(e.max_m, 0.015);
}

TEST(Localizer, RecoversFromAPoseJumpWithUnlabelledReflectors) {
  SmallSim sim;
  sim.labelled = false;
  Localizer loc(optionsFor(sim));
  run(sim, loc, 10.0, 2.0);
  ASSERT_TRUE(loc.initialized());
  sim.pose += Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0);
  const double jump_t = sim.t;
  const double last_bad = lastBadAfter(sim, loc, 3.0, jump_t, [](SmallSim&) {});
  ASSERT_GT(last_bad, 0.0);  // the jump itself is seen
  std::cout << "back under 2 cm " << last_bad - jump_t << " s after the jump" << std::endl;
  EXPECT_LE(last_bad - jump_t, 0.5);
  EXPECT_GE(loc.stats().recoveries, 1);
}

TEST(Localizer, APoseEstimateTheReflectorsContradictIsOverruled) {
  // rviz's 2D Pose Estimate a metre and 30 degrees off: said so, then the reflectors win.
  SmallSim sim;
  sim.labelled = false;
  Localizer loc(optionsFor(sim));
  loc.setPose(0.0, sim.pose + Eigen::Vector3d(1.0, 0.5, 0.5),
              Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  const double last_bad = lastBadAfter(sim, loc, 4.0, 0.0, [](SmallSim&) {});
  EXPECT_LE(last_bad, 1.0);
  EXPECT_GE(loc.stats().recoveries, 1);
  EXPECT_NE(loc.stats().last_problem.find("KALMAN_POSE_ESTIMATE_OVERRULED"), std::string::npos)
      << loc.stats().last_problem;
}

TEST(Localizer, AKidnappedRobotIsFoundAgainAndNeverClaimsAWrongPose) {
  // Lifted and set down anywhere in the Fig. 9 room, 10 times: a correct pose within 2 s,
  // and no published pose more than 10 cm off whose covariance's 3 sigma is under 10 cm
  // (from the first scan after the kidnap: before it, nothing can know).
  std::mt19937 where(17);
  std::uniform_real_distribution<double> x(0.6, 4.4), y(0.6, 4.9), yaw(-M_PI, M_PI);
  for (int kidnap = 0; kidnap < 10; ++kidnap) {
    SmallSim sim;
    sim.labelled = false;
    sim.rng.seed(100 + kidnap);
    Localizer loc(optionsFor(sim));
    run(sim, loc, 3.0, 2.0);
    ASSERT_TRUE(loc.initialized());
    sim.pose = Eigen::Vector3d(x(where), y(where), yaw(where));
    const double kidnap_t = sim.t;
    int overconfident = 0;
    const double last_bad = lastBadCountingOverconfident(sim, loc, 4.0, kidnap_t, &overconfident);
    std::cout << "kidnap " << kidnap << ": back under 2 cm after " << last_bad - kidnap_t << " s"
              << std::endl;
    EXPECT_LE(last_bad - kidnap_t, 2.0) << "kidnap " << kidnap;
    EXPECT_EQ(overconfident, 0) << "kidnap " << kidnap;
  }
}

TEST(Localizer, ASymmetricRoomIsReportedAmbiguousAndNeverLocksOnAGuess) {
  // Reflectors mirrored through the centre of a 6 x 4 m room: from anywhere, the view
  // turned by 180 degrees about the centre is the same.
  SmallSim sim;
  sim.labelled = false;
  sim.reflectors = {{1, {0.0, 1.0}}, {2, {6.0, 3.0}}, {3, {2.0, 0.0}}, {4, {4.0, 4.0}},
                    {5, {0.0, 3.5}}, {6, {6.0, 0.5}}, {7, {5.0, 0.0}}, {8, {1.0, 4.0}}};
  Localizer loc(optionsFor(sim));
  EXPECT_LT(firstPoseAt(sim, loc, 5.0), 0.0) << "locked on one of two equal poses";
  EXPECT_GE(loc.stats().ambiguous_poses, 10);
  EXPECT_NE(loc.stats().last_problem.find("KALMAN_AMBIGUOUS_POSE"), std::string::npos);
  ASSERT_EQ(loc.stats().ambiguous_candidates.size(), 2u);
  // The candidates: the truth and its twin.
  const Eigen::Vector2d twin(6.0 - sim.pose.x(), 4.0 - sim.pose.y());
  const auto& c = loc.stats().ambiguous_candidates;
  const double to_truth = std::min((c[0].head<2>() - sim.pose.head<2>()).norm(),
                                   (c[1].head<2>() - sim.pose.head<2>()).norm());
  const double to_twin = std::min((c[0].head<2>() - twin).norm(), (c[1].head<2>() - twin).norm());
  EXPECT_LT(to_truth, 0.1);
  EXPECT_LT(to_twin, 0.1);
}

/// SmallSim's eight reflectors mirrored through the centre of a 6 x 4 m room (every pose
/// has a twin 180 deg about (3, 2) that sees the same) and reflector 9, which breaks the
/// symmetry, in the map; the sim sees 9 only once `show_nine` (until then, say, hidden).
struct NearSymmetric {
  SmallSim sim;
  LocalizerOptions options;
  NearSymmetric() {
    sim.labelled = false;
    sim.reflectors = {{1, {0.0, 1.0}}, {2, {6.0, 3.0}}, {3, {2.0, 0.0}}, {4, {4.0, 4.0}},
                      {5, {0.0, 3.5}}, {6, {6.0, 0.5}}, {7, {5.0, 0.0}}, {8, {1.0, 4.0}}};
    options = optionsFor(sim);
    options.reflectors[9] = Eigen::Vector2d(3.0, 4.0);
  }
  void showNine() { sim.reflectors[9] = options.reflectors[9]; }
};

TEST(Localizer, AfterAJumpTwinPosesAreDecidedByTheEstimateUntilTheReflectorsConfirm) {
  NearSymmetric room;
  Localizer loc(room.options);
  loc.setPose(0.0, room.sim.pose, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
  run(room.sim, loc, 3.0, 2.0);
  ASSERT_FALSE(loc.unconfirmed());
  room.sim.pose += Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0);
  const double jump_t = room.sim.t;
  int overconfident = 0;
  const double last_bad = lastBadCountingOverconfident(room.sim, loc, 1.5, jump_t, &overconfident);
  std::cout << "twins: back under 2 cm " << last_bad - jump_t << " s after the jump" << std::endl;
  EXPECT_LE(last_bad - jump_t, 0.5) << loc.stats().last_problem;
  EXPECT_GE(loc.stats().prior_resolved, 1);
  EXPECT_NE(loc.stats().last_problem.find("nearest the estimate, unconfirmed"), std::string::npos)
      << loc.stats().last_problem;
  // Right, but not claimed certain: the twin explains the scans as well.
  EXPECT_TRUE(loc.unconfirmed());
  EXPECT_GT(loc.reportedCovariance()(0, 0), 0.1 * 0.1);
  EXPECT_EQ(overconfident, 0);
  // Reflector 9 comes into view: only the pose taken explains it, so it is confirmed.
  room.showNine();
  run(room.sim, loc, 1.0, room.sim.t);
  EXPECT_FALSE(loc.unconfirmed());
  EXPECT_GE(loc.stats().confirmed, 1);
  EXPECT_LT(loc.reportedCovariance()(0, 0), 0.01 * 0.01);
  EXPECT_LT((loc.ekf().state().head<2>() - room.sim.pose.head<2>()).norm(), 0.02);
}

TEST(Localizer, ATwinTakenWronglyIsLeftWhenTheReflectorsSingleOutTheOther) {
  // Kidnapped to the twin of a pose near the estimate: the estimate picks the wrong one of
  // the two; the covariance says so, and reflector 9 then shows the right one.
  NearSymmetric room;
  Localizer loc(room.options);
  loc.setPose(0.0, room.sim.pose, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
  run(room.sim, loc, 3.0, 2.0);
  const Eigen::Vector3d near = room.sim.pose + Eigen::Vector3d(0.2, 0.0, 0.1);
  room.sim.pose = Eigen::Vector3d(6.0 - near.x(), 4.0 - near.y(), wrapPi(near.z() + M_PI));
  const double kidnap_t = room.sim.t;
  int overconfident = 0;
  lastBadCountingOverconfident(room.sim, loc, 1.5, kidnap_t, &overconfident);
  EXPECT_GE(loc.stats().prior_resolved, 1);
  EXPECT_TRUE(loc.unconfirmed());
  EXPECT_EQ(overconfident, 0) << "the wrong twin was published as certain";
  room.showNine();
  const double shown_t = room.sim.t;
  const double last_bad = lastBadCountingOverconfident(room.sim, loc, 2.0, shown_t, &overconfident);
  EXPECT_LE(last_bad - shown_t, 0.5) << loc.stats().last_problem;
  EXPECT_FALSE(loc.unconfirmed());
  EXPECT_EQ(overconfident, 0);
}

TEST(Localizer, WithoutTheEstimatesHelpTwinPosesWaitForTheReflectors) {
  NearSymmetric room;
  room.options.recovery_prior_m = 0.0;
  Localizer loc(room.options);
  loc.setPose(0.0, room.sim.pose, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
  run(room.sim, loc, 3.0, 2.0);
  room.sim.pose += Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0);
  const double jump_t = room.sim.t;
  int overconfident = 0;
  const double last_bad = lastBadCountingOverconfident(room.sim, loc, 1.5, jump_t, &overconfident);
  EXPECT_GT(last_bad - jump_t, 1.4) << "took one of two equal poses";
  EXPECT_EQ(loc.stats().prior_resolved, 0);
  EXPECT_GE(loc.stats().ambiguous_poses, 5);
  EXPECT_TRUE(loc.lost());
  EXPECT_EQ(overconfident, 0);
}

}  // namespace
}  // namespace nav_kalman
