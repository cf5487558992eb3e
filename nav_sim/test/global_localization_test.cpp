// Issue 19's targets for global localization, in the simulator with unlabelled reflectors
// and no initial pose (nav_sim::evaluateGlobalLocalization: nav_kalman's localizer, the
// nodelet's code, on the simulator's encoders and NAV200 scans). Short runs here, three
// seeds per room; evaluate_localization --global runs ten and prints every episode.
#include <gtest/gtest.h>

#include <nav_world/world.h>

#include <sstream>
#include <string>

#include "nav_sim/global_localization_eval.h"

namespace {

using nav_sim::EpisodeResult;
using nav_sim::GlobalEvalResult;

nav_world::World load(const std::string& name) {
  using namespace nav_world;
  return loadWorld(std::string(NAV_WORLD_DIR) + "/" + name,
                   kRoom | kRobot | kObstacles | kReflectors | kSensors,
                   kStart | kGoal | kObstacles | kDisturbances);
}

std::string describe(const EpisodeResult& e) {
  std::ostringstream s;
  s << toString(e.kind) << " at " << e.t_s << " s: view " << e.view_s << " s, first pose "
    << e.first_pose_s << " s, right from " << e.correct_s << " s, overconfident until "
    << e.overconfident_s << " s (" << e.overconfident_error_m << " m), max error " << e.max_error_m
    << " m";
  return s.str();
}

/// The targets: first pose within 1 s of the first scan with 3 or more reflectors, and
/// right then; right again within 0.5 s of the 0.3 m / 10 deg jump and within 2 s of a
/// kidnap; never a wrong pose published as certain, except until the first whole scan
/// after the event has shown it (two scan periods: nothing can know sooner).
void expectTargets(const GlobalEvalResult& r, const std::string& what) {
  ASSERT_FALSE(r.episodes.empty());
  const double grace_s = 2.0 * r.scan_period_s;
  for (const auto& e : r.episodes) {
    SCOPED_TRACE(what + ", " + describe(e));
    ASSERT_GE(e.view_s, 0.0) << "no scan with 3 reflectors: the room does not test this";
    switch (e.kind) {
      case EpisodeResult::Kind::kStart:
        EXPECT_GE(e.first_pose_s, 0.0);
        EXPECT_LE(e.first_pose_s - e.view_s, 1.0);
        EXPECT_GE(e.correct_s, 0.0);
        EXPECT_LE(e.correct_s - e.view_s, 1.0);
        EXPECT_LT(e.overconfident_s, 0.0) << "the first pose was wrong and claimed right";
        break;
      case EpisodeResult::Kind::kJump:
        EXPECT_GE(e.correct_s, 0.0);
        EXPECT_LE(e.correct_s, 0.5);
        EXPECT_LE(e.overconfident_s, grace_s);
        break;
      case EpisodeResult::Kind::kKidnap:
        EXPECT_GE(e.correct_s, 0.0);
        EXPECT_LE(e.correct_s, 2.0);
        EXPECT_LE(e.overconfident_s, grace_s);
        break;
    }
  }
}

class GlobalLocalizationTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GlobalLocalizationTest, StartsJumpsAndKidnapsWithinTheTargets) {
  const auto world = load(GetParam());
  for (unsigned seed = 1; seed <= 3; ++seed) {
    nav_sim::GlobalEvalOptions o;
    o.seed = seed;
    o.rounds = 2;
    const auto r = nav_sim::evaluateGlobalLocalization(world, o);
    EXPECT_EQ(r.episodes.size(), 5u);
    EXPECT_GE(r.recoveries, 4) << "each jump and kidnap re-initialises the filter";
    expectTargets(r, GetParam() + " seed " + std::to_string(seed));
  }
}

// The Fig. 9 room (eight reflectors) and the 24-obstacle room (twelve, some hidden by
// obstacles from some poses).
INSTANTIATE_TEST_SUITE_P(Rooms, GlobalLocalizationTest,
                         ::testing::Values("fig9.yaml", "large_room.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(0, param_info.param.find('.'));
                         });

TEST(GlobalLocalizationNearSymmetricRoom, AJumpsTwinPosesAreDecidedByTheEstimate) {
  // The 24-obstacle room's reflectors are symmetric under a half turn but for four: from
  // some places the reflectors in view fit two poses. Seeds 4 and 17 (rounds of 3) meet
  // that after a jump: the estimate, 0.3 m off, decides, and the targets still hold.
  const auto world = load("large_room.yaml");
  long decided = 0;
  for (unsigned seed : {4u, 17u}) {
    nav_sim::GlobalEvalOptions o;
    o.seed = seed;
    o.rounds = 3;
    const auto r = nav_sim::evaluateGlobalLocalization(world, o);
    decided += r.prior_resolved;
    expectTargets(r, "large_room.yaml seed " + std::to_string(seed));
  }
  EXPECT_GE(decided, 2) << "the twin poses did not come up: the test no longer tests them";
}

TEST(GlobalLocalizationSymmetricRoom, ReportsTheAmbiguityAndNeverLocksOnWrongly) {
  // Half-turn symmetric: every pose has a twin that sees the same, wherever it drives.
  const auto world = load("symmetric_room.yaml");
  for (unsigned seed = 1; seed <= 3; ++seed) {
    nav_sim::GlobalEvalOptions o;
    o.seed = seed;
    o.rounds = 1;
    const auto r = nav_sim::evaluateGlobalLocalization(world, o);
    EXPECT_GT(r.ambiguous_reports, 0);
    for (const auto& e : r.episodes) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", " + describe(e));
      EXPECT_LT(e.overconfident_s, 0.0) << "a wrong pose published as certain";
    }
  }
}

TEST(GlobalLocalizationEval, RejectsOptionsThatMakeNoSense) {
  const auto world = load("fig9.yaml");
  nav_sim::GlobalEvalOptions o;
  o.episode_s = 0.0;
  EXPECT_THROW(nav_sim::evaluateGlobalLocalization(world, o), std::invalid_argument);
  o = {};
  o.wall_margin_m = 3.0;  // wider than half the room
  EXPECT_THROW(nav_sim::evaluateGlobalLocalization(world, o), std::runtime_error);
}

}  // namespace
