#include "nav_kalman/localizer.h"

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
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

// The figures nav_kalman/README.md quotes for this generator (5 seeds x 30 s).
constexpr double kReadmeRmsM = 0.00070, kReadmeMaxM = 0.0026, kReadmeHeadingDeg = 0.059;

/// A SmallSim whose scan noise and wheel slip come from `seed`.
SmallSim seeded(unsigned seed) {
  SmallSim sim;
  sim.rng.seed(seed);
  sim.slip_rng.seed(1000 + seed);
  return sim;
}

// nav_kalman/README.md quotes these figures (5 seeds x 30 s, realistic odometry): the test
// holds them with a 25 % margin.
TEST(Localizer, InitialisesByTriangulationAndTracks) {
  double sum_rms = 0.0, worst_max = 0.0, sum_heading = 0.0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    SmallSim sim = seeded(seed);
    Localizer loc(optionsFor(sim));
    const Errors e = run(sim, loc, 30.0, 2.0);
    std::cout << "seed " << seed << ": rms " << e.rms_m * 1000 << " mm, max " << e.max_m * 1000
              << " mm, heading rms " << e.heading_rms_deg << " deg" << std::endl;
    ASSERT_TRUE(loc.initialized());
    ASSERT_GT(e.samples, 2000);
    EXPECT_EQ(loc.stats().recoveries, 0);
    EXPECT_GT(loc.stats().accepted, 0.95 * static_cast<double>(loc.stats().observations));
    sum_rms += e.rms_m;
    worst_max = std::max(worst_max, e.max_m);
    sum_heading += e.heading_rms_deg;
  }
  std::cout << "mean rms " << sum_rms / 5 * 1000 << " mm, worst max " << worst_max * 1000
            << " mm, mean heading rms " << sum_heading / 5 << " deg" << std::endl;
  EXPECT_LE(sum_rms / 5, 1.25 * kReadmeRmsM);
  EXPECT_LE(worst_max, 1.25 * kReadmeMaxM);
  EXPECT_LE(sum_heading / 5, 1.25 * kReadmeHeadingDeg);
}

/// Chi-square quantile (Wilson-Hilferty; within 1 % of the exact value for k >= 30).
double chiSquareQuantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// The covariance the localizer publishes (reportedCovariance) is what rviz shows and what
// the planner's margins and any user trust. Over kRuns runs with realistic odometry, the
// NEES (e' P^-1 e) averaged over the runs at each instant lies within the two-sided 99 %
// bounds of chi-square(n kRuns) / kRuns at nearly every instant, and its mean over the
// instants is within 25 % of n: for the pose (n = 3), and for the position (n = 2) and the
// heading (n = 1) on their own, so that an over-confident heading cannot hide behind a
// cautious position (the defaults before this test: heading error variance 1.9 times the
// published one, position 0.5 times; the 3-dof NEES alone was 2.86, inside).
TEST(Localizer, PublishedCovarianceIsConsistent) {
  constexpr int kRuns = 24;
  constexpr double kFirst = 3.0, kEvery = 0.5, kLast = 30.0;
  const int instants = static_cast<int>(std::lround((kLast - kFirst) / kEvery)) + 1;
  struct Nees {
    const char* what;
    int dof;
    std::vector<double> sum;
    std::vector<int> n;
  };
  std::vector<Nees> nees{{"pose", 3, {}, {}}, {"position", 2, {}, {}}, {"heading", 1, {}, {}}};
  for (auto& x : nees) {
    x.sum.assign(static_cast<size_t>(instants), 0.0);
    x.n.assign(static_cast<size_t>(instants), 0);
  }
  for (int k = 0; k < kRuns; ++k) {
    SmallSim sim = seeded(100 + static_cast<unsigned>(k));
    Localizer loc(optionsFor(sim));
    run(sim, loc, kLast + 0.2, 0.0, 0, {}, [&](const SmallSim::Tick& tick) {
      const long centis = std::lround(tick.wheels.t_s * 100.0);
      if (!loc.initialized() || centis % std::lround(kEvery * 100.0) != 0 ||
          tick.wheels.t_s < kFirst - 1e-9) {
        return;
      }
      const auto i = static_cast<size_t>(std::lround((tick.wheels.t_s - kFirst) / kEvery));
      if (i >= static_cast<size_t>(instants)) return;
      const Eigen::Vector3d e(loc.ekf().state()(kX) - tick.truth.x(),
                              loc.ekf().state()(kY) - tick.truth.y(),
                              wrapPi(loc.ekf().state()(kTheta) - tick.truth.z()));
      const Eigen::Matrix3d P = loc.reportedCovariance().topLeftCorner<3, 3>();
      const Eigen::Vector2d ep = e.head<2>();
      const double values[] = {e.dot(P.ldlt().solve(e)),
                               ep.dot(P.topLeftCorner<2, 2>().ldlt().solve(ep)),
                               e(2) * e(2) / P(2, 2)};
      for (size_t j = 0; j < nees.size(); ++j) {
        nees[j].sum[i] += values[j];
        ++nees[j].n[i];
      }
    });
  }
  for (const auto& x : nees) {
    SCOPED_TRACE(x.what);
    const double dof = x.dof;
    const double lo = chiSquareQuantile(dof * kRuns, -2.576) / kRuns;
    const double hi = chiSquareQuantile(dof * kRuns, 2.576) / kRuns;
    int inside = 0;
    double total = 0.0;
    for (int i = 0; i < instants; ++i) {
      ASSERT_EQ(x.n[static_cast<size_t>(i)], kRuns) << "instant " << i;
      const double mean = x.sum[static_cast<size_t>(i)] / kRuns;
      inside += (mean >= lo && mean <= hi) ? 1 : 0;
      total += mean;
    }
    std::cout << x.what << ": average NEES " << total / instants << " (" << x.dof
              << " if consistent), 99 % bounds [" << lo << ", " << hi << "], " << inside << " of "
              << instants << " instants inside" << std::endl;
    EXPECT_GE(inside, 0.9 * instants);
    EXPECT_GT(total / instants, dof * 0.75);
    EXPECT_LT(total / instants, dof * 1.25);
  }
}

TEST(Localizer, AssociatesUnlabelledReflectors) {
  SmallSim sim;
  sim.labelled = false;
  Localizer loc(optionsFor(sim));
  // Unlabelled reflectors need a first pose: rviz's 2D Pose Estimate, 10 cm off.
  loc.setPose(0.0, sim.pose + Eigen::Vector3d(0.1, -0.05, 0.02),
              Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal());
  const Errors e = run(sim, loc, 20.0, 2.0);
  EXPECT_LT(e.rms_m, 0.005);
  EXPECT_GT(loc.stats().accepted, 0.9 * static_cast<double>(loc.stats().observations));
  EXPECT_EQ(loc.stats().unknown_id, 0);
}

TEST(Localizer, MatchesEachUnlabelledObservationToTheRightReflector) {
  // A map with two reflectors 10 cm apart (closer than the gate at 3 m: ambiguous) and
  // three single ones; the robot at the origin facing +x, the NAV200 mounted ahead.
  LocalizerOptions o;
  o.wheel_radius_m = 0.075;
  o.wheel_base_m = 0.4;
  o.mount = {0.1, 0.0, 0.0};
  o.reflectors = {
      {1, {3.0, 0.0}}, {2, {0.0, 3.0}}, {3, {-3.0, 0.0}}, {4, {0.0, -3.0}}, {5, {0.0, -2.9}}};
  Localizer loc(o);
  loc.setPose(0.0, Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(1e-4, 1e-4, 1e-5).asDiagonal());
  ASSERT_TRUE(loc.addWheels({0.0, 0.0, 0.0, 0.0, 0.0}));
  // Range and bearing from the sensor at (0.1, 0) to a map point.
  auto seen = [](double x, double y) {
    return std::make_pair(std::hypot(x - 0.1, y), std::atan2(y, x - 0.1));
  };
  for (const auto& [id, position] : o.reflectors) {
    if (id >= 4) continue;
    const auto [range, bearing] = seen(position.x(), position.y());
    EXPECT_EQ(loc.associate(range, bearing), std::optional<int>(id)) << "reflector " << id;
    // 2 cm and 0.2 deg off: still the same reflector.
    EXPECT_EQ(loc.associate(range + 0.02, bearing + 0.0035), std::optional<int>(id));
  }
  const auto [r45, b45] = seen(0.0, -2.95);
  EXPECT_EQ(loc.associate(r45, b45), std::optional<int>(Localizer::kAmbiguousMatch));
  const auto [r_none, b_none] = seen(2.0, 2.0);  // no reflector there
  EXPECT_EQ(loc.associate(r_none, b_none), std::nullopt);

  // The same three through a scan: one accepted, one dropped as ambiguous, one unassociated.
  ReflectorScan scan;
  scan.stamp_s = 0.005;
  scan.scan_time_s = 0.0;
  const auto [r2, b2] = seen(0.0, 3.0);
  scan.range_m = {r2, r45, r_none};
  scan.bearing_rad = {b2, b45, b_none};
  scan.id = {-1, -1, -1};
  loc.addScan(scan);
  ASSERT_TRUE(loc.addWheels({0.01, 0.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(loc.stats().observations, 3);
  EXPECT_EQ(loc.stats().accepted, 1);
  EXPECT_EQ(loc.stats().ambiguous, 1);
  EXPECT_EQ(loc.stats().unassociated, 1);
  EXPECT_EQ(loc.stats().unknown_id, 0);
}

TEST(Localizer, RecoversFromAPoseJumpByTriangulation) {
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  run(sim, loc, 10.0, 2.0);
  // Wheel slip: the true pose jumps 0.3 m / 10 deg against odometry.
  sim.pose += Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0);
  const double jump_t = sim.t;
  double recovered_at = -1.0;
  run(sim, loc, 3.0, 0.0, 0, {}, [&](const SmallSim::Tick& tick) {
    const double d = positionError(loc, tick);
    if (recovered_at < 0 && d < 0.02) recovered_at = tick.wheels.t_s;
    if (d >= 0.02) recovered_at = -1.0;
  });
  ASSERT_GT(recovered_at, 0.0) << "never back under 2 cm";
  std::cout << "back under 2 cm " << recovered_at - jump_t << " s after the jump" << std::endl;
  // The target (../shared/SPEC.md) and the README's claim: back within 0.5 s (measured
  // 0.385 s: three 8 Hz scans).
  EXPECT_LE(recovered_at - jump_t, 0.5);
  EXPECT_GE(loc.stats().recoveries, 1);
}

/// Fig. 7 (a) from t0: 0.5 s of NAV200 data as if from 0.3 m away along x (four revolutions
/// of 0.125 s; the one starting at t0 + 0.5 is clean again). For the disturb argument.
std::function<void(SmallSim&)> fig7aOffset(double t0) {
  return [t0](SmallSim& s) {
    s.measurement_offset =
        (s.t >= t0 && s.t < t0 + 0.5 - 1e-6) ? Eigen::Vector2d(0.3, 0.0) : Eigen::Vector2d::Zero();
  };
}

TEST(Localizer, ScansThatMeetAtTheRevolutionsEndKeepTheirOutcomeForTheRecovery) {
  // A standing robot 0.3 m / 10 deg from the estimate, noise-free labelled reflectors; two
  // of them just either side of straight ahead, so that each scan's last observation comes
  // 2 ms before the next scan's first, after the wheel sample that the next scan rewinds
  // to. Replaying that observation must not take back the rest of its scan's outcome: the
  // third failing scan re-initialises (before, every other scan looked half failed and the
  // recovery waited, in the 24-obstacle room up to 1.6 s).
  LocalizerOptions o;
  o.wheel_radius_m = 0.075;
  o.wheel_base_m = 0.40;
  o.reflectors = {{1, {6.0, 2.0 + 4.0 * std::tan(0.05)}},
                  {2, {6.0, 2.0 - 4.0 * std::tan(0.05)}},
                  {3, {2.0, 6.0}},
                  {4, {-1.0, 2.5}}};
  Localizer loc(o);
  const Eigen::Vector3d truth(2.0, 2.0, 0.0);
  loc.setPose(0.0, truth + Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0),
              Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal());
  constexpr double kScan = 0.125, kWheelDt = 0.01;
  auto scan_at = [&](double stamp) {
    ReflectorScan s;
    s.stamp_s = stamp;
    s.scan_time_s = kScan;
    for (const auto& [id, p] : o.reflectors) {
      const Eigen::Vector2d d = p - truth.head<2>();
      s.range_m.push_back(d.norm());
      s.bearing_rad.push_back(wrapPi(std::atan2(d.y(), d.x()) - truth.z()));
      s.id.push_back(id);
    }
    return s;
  };
  double t = 0.0;
  int scans = 0;
  while (scans < 3) {
    ASSERT_TRUE(loc.addWheels({t, 0.0, 0.0, 0.0, 0.0}));
    t += kWheelDt;
    if (t >= (scans + 1) * kScan + 0.003) {  // a revolution ended: its scan arrives
      loc.addScan(scan_at(scans * kScan));
      ++scans;
    }
  }
  for (int k = 0; k < 3; ++k, t += kWheelDt) ASSERT_TRUE(loc.addWheels({t, 0.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(loc.stats().recoveries, 1) << loc.stats().last_problem;
  EXPECT_LT((loc.ekf().state().head<2>() - truth.head<2>()).norm(), 0.005);
  EXPECT_LT(std::abs(wrapPi(loc.ekf().state()(kTheta) - truth.z())), 0.005);
}

TEST(Localizer, BridgesAShortGlitchOfTheNavigatorWithOdometry) {
  // Fig. 7 (a): 0.5 s of NAV200 data as if from 0.3 m away (same heading): the filter keeps
  // to odometry and never leaves 2 cm.
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  run(sim, loc, 10.0, 2.0);
  const double t0 = sim.t;
  const double last_bad = lastBadAfter(sim, loc, 3.0, t0, fig7aOffset(t0));
  EXPECT_LT(last_bad, 0.0) << "error over 2 cm at " << last_bad - t0 << " s";
  EXPECT_EQ(loc.stats().recoveries, 0);
  EXPECT_GT(loc.stats().rejected_gate, 10);
}

TEST(Localizer, APersistentShiftWithoutTurningIsRecoveredAfterLonger) {
  // The same offset, persistent: a real move of the robot (slip without turning) after all.
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  run(sim, loc, 10.0, 2.0);
  const double t0 = sim.t;
  sim.pose += Eigen::Vector3d(0.3, 0.0, 0.0);
  const double last_bad = lastBadAfter(sim, loc, 3.0, t0, [](SmallSim&) {});
  ASSERT_GT(last_bad, 0.0);
  // recovery_scans_translation = 5 scans of 0.125 s, then the triangulation.
  EXPECT_GT(last_bad - t0, 0.5);
  EXPECT_LT(last_bad - t0, 1.0);
  EXPECT_GE(loc.stats().recoveries, 1);
}

/// Positioning mode: `seconds` of the NAV200's own poses (nav200_link in map at the end of
/// each head revolution, sigma 5 mm / 0.002 rad, with the sim's measurement offset) and
/// odometry, no reflectors; `disturb` before each revolution. Returns the last wheel-sample
/// time after `from` with the error >= 2 cm (-1: none).
double lastBadOnNavigatorPoses(SmallSim& sim, Localizer& loc, double seconds, double from,
                               const std::function<void(SmallSim&)>& disturb) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  if (sim.t == 0.0) {
    EXPECT_TRUE(loc.addWheels(sim.wheels()));
  }
  double last_bad = -1.0;
  const double end = sim.t + seconds;
  std::vector<SmallSim::Tick> ticks;
  while (sim.t < end) {
    disturb(sim);
    ticks.clear();
    sim.scan(&ticks);
    for (const auto& tick : ticks) {
      loc.addWheels(tick.wheels);
      const double d = (loc.ekf().state().head<2>() - tick.truth.head<2>()).norm();
      if (loc.initialized() && tick.wheels.t_s >= from && d >= 0.02) last_bad = tick.wheels.t_s;
    }
    const double c = std::cos(sim.pose.z()), sn = std::sin(sim.pose.z());
    SensorPose p;
    p.t_s = sim.t;
    p.pose << sim.pose.x() + c * sim.mount.x_m - sn * sim.mount.y_m + sim.measurement_offset.x() +
                  0.005 * n(rng),
        sim.pose.y() + sn * sim.mount.x_m + c * sim.mount.y_m + sim.measurement_offset.y() +
            0.005 * n(rng),
        wrapPi(sim.pose.z() + sim.mount.yaw_rad + 0.002 * n(rng));
    p.covariance = Eigen::Vector3d(0.005 * 0.005, 0.005 * 0.005, 0.002 * 0.002).asDiagonal();
    loc.addSensorPose(p);
  }
  return last_bad;
}

TEST(Localizer, PositioningModeRecoversFromAPoseJumpOnTheNavigatorsPose) {
  // Positioning mode has no reflectors to triangulate: after a 0.3 m / 10 deg jump of the
  // true pose (slip, a push) every NAV200 pose falls outside the gate; the filter restarts
  // on the NAV200's pose after recovery_scans (3) of them. Before, it rejected them for
  // good and dead-reckoned on (found closed loop on robot.launch: 0.2 m off for the rest
  // of the run).
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  EXPECT_LT(lastBadOnNavigatorPoses(sim, loc, 5.0, 1.0, [](SmallSim&) {}), 0.0);
  const double jump_t = sim.t;
  sim.pose += Eigen::Vector3d(0.3, 0.0, 10.0 * M_PI / 180.0);
  const double last_bad = lastBadOnNavigatorPoses(sim, loc, 3.0, jump_t, [](SmallSim&) {});
  ASSERT_GT(last_bad, 0.0);
  std::cout << "back under 2 cm " << last_bad - jump_t << " s after the jump" << std::endl;
  EXPECT_LE(last_bad - jump_t, 0.5);  // issue 17's recovery target in this mode
  EXPECT_EQ(loc.stats().pose_recoveries, 1);
  EXPECT_EQ(loc.stats().poses_rejected, 3);
}

TEST(Localizer, PositioningModeBridgesAShortOffsetOfTheNavigator) {
  // Fig. 7 (a) in positioning mode: 0.5 s (four poses) as if from 0.3 m away, same
  // heading: a disagreement in position only waits for recovery_scans_translation (5)
  // poses, so odometry bridges the glitch and the filter never leaves 2 cm.
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  lastBadOnNavigatorPoses(sim, loc, 5.0, 1.0, [](SmallSim&) {});
  const double t0 = sim.t;
  const double last_bad = lastBadOnNavigatorPoses(sim, loc, 3.0, t0, fig7aOffset(t0));
  EXPECT_LT(last_bad, 0.0) << "error over 2 cm at " << last_bad - t0 << " s";
  EXPECT_EQ(loc.stats().pose_recoveries, 0);
  EXPECT_EQ(loc.stats().poses_rejected, 4);
}

TEST(Localizer, LateScansAreAppliedAtTheirOwnInstants) {
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  // Every scan arrives two revolutions (0.25 s) late: still every observation is used.
  const Errors e = run(sim, loc, 20.0, 2.0, 2);
  EXPECT_LT(e.rms_m, 0.006);
  EXPECT_EQ(loc.stats().stale, 0);
}

TEST(Localizer, RejectsBadAndStaleInput) {
  SmallSim sim;
  Localizer loc(optionsFor(sim));
  run(sim, loc, 5.0, 2.0);
  const StateVector before = loc.ekf().state();
  const double t = loc.time();
  WheelSample bad{t + 0.01, std::nan(""), 0.0, 0.0, 0.0};
  EXPECT_FALSE(loc.addWheels(bad));
  EXPECT_EQ(loc.stats().invalid, 1);
  WheelSample old = sim.wheels();
  old.t_s = t - 1.0;
  EXPECT_FALSE(loc.addWheels(old));
  EXPECT_EQ(loc.stats().out_of_order, 1);
  EXPECT_EQ(loc.ekf().state(), before);
  // A scan from 3 s ago (history is 2 s): rejected as stale.
  ReflectorScan stale;
  stale.stamp_s = t - 3.0;
  stale.scan_time_s = 0.125;
  stale.range_m = {2.0};
  stale.bearing_rad = {1.0};
  stale.id = {1};
  loc.addScan(stale);
  EXPECT_EQ(loc.stats().stale, 1);
  // Mismatched lengths, an unknown id.
  ReflectorScan broken = stale;
  broken.stamp_s = t;
  broken.id = {};
  loc.addScan(broken);
  EXPECT_EQ(loc.stats().invalid, 2);
  ReflectorScan unknown = stale;
  unknown.stamp_s = t - 0.05;  // seen 0.03 s ago: applied now, by replay
  unknown.id = {99};
  loc.addScan(unknown);
  EXPECT_EQ(loc.stats().unknown_id, 1);
  EXPECT_NE(loc.stats().last_problem.find("KALMAN_UNKNOWN_REFLECTOR"), std::string::npos);
  EXPECT_TRUE(loc.ekf().state().allFinite());
}

TEST(Localizer, OptionsAreValidated) {
  SmallSim sim;
  LocalizerOptions o = optionsFor(sim);
  EXPECT_NO_THROW(Localizer{o});
  o.wheel_base_m = 0.0;
  EXPECT_THROW(Localizer{o}, ConfigError);
  EXPECT_THROW(Localizer{LocalizerOptions{}}, ConfigError);  // no geometry: the world's
  o = optionsFor(sim);
  o.reflectors[-3] = Eigen::Vector2d(1, 1);
  EXPECT_THROW(Localizer{o}, ConfigError);
  o = optionsFor(sim);
  o.recovery_prior_m = -1.0;
  EXPECT_THROW(Localizer{o}, ConfigError);
  o = optionsFor(sim);
  o.recovery_prior_rad = std::nan("");
  EXPECT_THROW(Localizer{o}, ConfigError);
}

}  // namespace
}  // namespace nav_kalman
