#include "nav_sim/global_localization_eval.h"

#include <nav_kalman/localizer.h>
#include <nav_kalman/world_options.h>
#include <nav_world/common.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "nav_sim/simulator.h"

namespace nav_sim {
namespace {

using nav_world::kDegPerRad;
using nav_world::kPi;
using nav_world::wrapPi;

void check(const GlobalEvalOptions& o) {
  const bool ok = o.rounds >= 0 && o.episode_s > 0.0 && o.speed_mps >= 0.0 &&
                  o.slip_sigma.value_or(0.0) >= 0.0 && o.wall_margin_m >= 0.0 && o.jump_m >= 0.0 &&
                  o.correct_m > 0.0 && o.correct_deg > 0.0 && o.wrong_m > 0.0;
  if (!ok) {
    throw std::invalid_argument(
        "global localization evaluation: rounds, lengths, speeds, margins and thresholds must "
        "be >= 0 (episode_s and the thresholds > 0)");
  }
}

/// The robot at p keeps more than margin_m from every obstacle.
bool clearOfObstacles(const nav_world::World& world, const Eigen::Vector2d& p, double margin_m) {
  return std::all_of(world.obstacles.begin(), world.obstacles.end(), [&](const auto& ob) {
    return (p - ob.center_m).norm() > ob.radius_m + world.robot.radius_m + margin_m;
  });
}

/// A pose at least wall_margin_m inside the walls, clear of every obstacle by the robot's
/// radius and 0.3 m, heading anywhere.
Pose2 randomPose(const nav_world::World& world, const GlobalEvalOptions& o, std::mt19937& rng) {
  const auto& room = world.room;
  if (room.x_max_m - room.x_min_m <= 2.0 * o.wall_margin_m ||
      room.y_max_m - room.y_min_m <= 2.0 * o.wall_margin_m) {
    throw std::runtime_error("global localization evaluation: " + world.source +
                             " is not wider than twice the wall margin " +
                             std::to_string(o.wall_margin_m) + " m");
  }
  std::uniform_real_distribution<double> ux(room.x_min_m + o.wall_margin_m,
                                            room.x_max_m - o.wall_margin_m);
  std::uniform_real_distribution<double> uy(room.y_min_m + o.wall_margin_m,
                                            room.y_max_m - o.wall_margin_m);
  std::uniform_real_distribution<double> uyaw(-kPi, kPi);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (clearOfObstacles(world, p, 0.3)) return {p.x(), p.y(), uyaw(rng)};
  }
  throw std::runtime_error("global localization evaluation: no pose " +
                           std::to_string(o.wall_margin_m) + " m inside the walls of " +
                           world.source + " is clear of obstacles");
}

/// The robot at (x, y) is inside the walls and clear of every obstacle, by 5 cm.
bool clearAt(const nav_world::World& world, double x, double y) {
  constexpr double kMarginM = 0.05;
  const double r = world.robot.radius_m + kMarginM;
  const auto& room = world.room;
  if (x < room.x_min_m + r || x > room.x_max_m - r || y < room.y_min_m + r || y > room.y_max_m - r)
    return false;
  return clearOfObstacles(world, Eigen::Vector2d(x, y), kMarginM);
}

/// The arc from `from` at speed v and turn rate omega for `seconds` stays clear.
bool arcClear(const nav_world::World& world, const Pose2& from, double v, double omega,
              double seconds) {
  constexpr int kSamples = 20;
  for (int k = 1; k <= kSamples; ++k) {
    const double t = seconds * k / kSamples;
    const double th = from.yaw + omega * t;
    const double x = std::abs(omega) > 1e-9
                         ? from.x + v / omega * (std::sin(th) - std::sin(from.yaw))
                         : from.x + v * t * std::cos(from.yaw);
    const double y = std::abs(omega) > 1e-9
                         ? from.y - v / omega * (std::cos(th) - std::cos(from.yaw))
                         : from.y + v * t * std::sin(from.yaw);
    if (!clearAt(world, x, y)) return false;
  }
  return true;
}

}  // namespace

const char* toString(EpisodeResult::Kind kind) {
  switch (kind) {
    case EpisodeResult::Kind::kStart:
      return "start";
    case EpisodeResult::Kind::kJump:
      return "jump";
    case EpisodeResult::Kind::kKidnap:
      return "kidnap";
  }
  return "?";
}

GlobalEvalResult evaluateGlobalLocalization(const nav_world::World& world_in,
                                            const GlobalEvalOptions& o) {
  check(o);
  if (!world_in.nav200) {
    throw std::invalid_argument("global localization evaluation: " + world_in.source +
                                " has no sensors.nav200");
  }
  std::mt19937 rng(o.seed);
  nav_world::World world = world_in;
  world.disturbances.clear();
  const Pose2 start = randomPose(world, o, rng);
  world.start = {start.x, start.y, start.yaw};

  SimOptions so = simOptionsFromWorld(world, SimOptions{});
  so.seed = o.seed;
  if (o.slip_sigma) so.slip_sigma = *o.slip_sigma;
  so.nav200_report_ids = false;  // what a device without a landmark layout reports
  Simulator sim(world, so);
  sim.enableLaser(false);
  nav_kalman::Localizer loc(nav_kalman::fromWorld(world));

  GlobalEvalResult result;
  result.scan_period_s = 1.0 / world.nav200->rate_hz;
  const double b = world.robot.wheel_base_m;
  const double cx = 0.5 * (world.room.x_min_m + world.room.x_max_m);
  const double cy = 0.5 * (world.room.y_min_m + world.room.y_max_m);
  std::uniform_real_distribution<double> radius(0.6, 1.5);
  std::bernoulli_distribution left_turn(0.5);
  constexpr double kDt = 0.01;

  std::vector<EpisodeResult::Kind> kinds{EpisodeResult::Kind::kStart};
  for (int r = 0; r < o.rounds; ++r) {
    kinds.push_back(EpisodeResult::Kind::kJump);
    kinds.push_back(EpisodeResult::Kind::kKidnap);
  }
  for (const auto kind : kinds) {
    EpisodeResult ep;
    ep.kind = kind;
    ep.fewest_in_view = static_cast<int>(world.reflectors.size());
    ep.t_s = sim.time();
    const Pose2 truth = sim.truth();
    nav_world::Disturbance d;
    d.t_s = sim.time();
    d.kind = nav_world::Disturbance::Kind::kPoseJump;
    Pose2 after = truth;
    if (kind == EpisodeResult::Kind::kJump) {
      // Toward the room's centre, or the nearest direction from it that does not push the
      // robot into an obstacle or a wall (slip cannot).
      const double toward = std::atan2(cy - truth.y, cx - truth.x);
      double dir = toward;
      for (int k = 0; k < 12; ++k) {
        const int step = (k + 1) / 2;  // 0, 1, 1, 2, 2, ...: 30 deg each, either side
        const double a = toward + (k % 2 == 0 ? 1.0 : -1.0) * static_cast<double>(step) * kPi / 6.0;
        if (clearAt(world, truth.x + o.jump_m * std::cos(a), truth.y + o.jump_m * std::sin(a))) {
          dir = a;
          break;
        }
      }
      d.dx_m = o.jump_m * std::cos(dir);
      d.dy_m = o.jump_m * std::sin(dir);
      d.dyaw_rad = (left_turn(rng) ? 1.0 : -1.0) * o.jump_deg / kDegPerRad;
      sim.addDisturbance(d);
      after = {truth.x + d.dx_m, truth.y + d.dy_m, wrapPi(truth.yaw + d.dyaw_rad)};
    } else if (kind == EpisodeResult::Kind::kKidnap) {
      const Pose2 to = randomPose(world, o, rng);
      d.dx_m = to.x - truth.x;
      d.dy_m = to.y - truth.y;
      d.dyaw_rad = wrapPi(to.yaw - truth.yaw);
      sim.addDisturbance(d);
      after = to;
    }
    // A gentle arc (it stays within speed x episode_s of where it began) that keeps clear
    // of the obstacles and the walls; where none does, a turn on the spot.
    double v = 0.0, omega = o.speed_mps / 0.5;
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double w = (left_turn(rng) ? 1.0 : -1.0) * o.speed_mps / radius(rng);
      if (arcClear(world, after, o.speed_mps, w, o.episode_s)) {
        v = o.speed_mps;
        omega = w;
        break;
      }
    }
    sim.command(v - 0.5 * b * omega, v + 0.5 * b * omega);

    double right_since = -1.0;  // right from then on (negative: not right now)
    const double end_t = ep.t_s + o.episode_s;
    while (sim.time() < end_t - 1e-9) {
      sim.step(kDt);
      for (const auto& w : sim.takeWheels()) {
        loc.addWheels({w.t_s, w.left_rad, w.right_rad, w.left_radps, w.right_radps});
        const Pose2 now = sim.truth();
        if (!loc.initialized()) {
          right_since = -1.0;
          continue;
        }
        if (kind == EpisodeResult::Kind::kStart && ep.first_pose_s < 0.0)
          ep.first_pose_s = w.t_s - ep.t_s;
        const auto& s = loc.ekf().state();
        const double error = std::hypot(s(0) - now.x, s(1) - now.y);
        const double heading_deg = std::abs(wrapPi(s(2) - now.yaw)) * kDegPerRad;
        const Eigen::Matrix2d P = loc.reportedCovariance().topLeftCorner<2, 2>();
        const double sigma = std::sqrt(
            std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .maxCoeff()));
        ep.max_error_m = std::max(ep.max_error_m, error);
        if (error > o.wrong_m && 3.0 * sigma < o.wrong_m) {
          ep.overconfident_s = w.t_s - ep.t_s;
          ep.overconfident_error_m = error;
        }
        const bool right = error < o.correct_m && heading_deg < o.correct_deg;
        if (!right) right_since = -1.0;
        if (right && right_since < 0.0) right_since = w.t_s;
      }
      for (const auto& scan : sim.takeScans()) {
        loc.addScan({scan.stamp_s, scan.scan_time_s, scan.range_m, scan.bearing_rad, scan.id});
        // A whole scan after the event (one in progress then saw partly the old pose).
        if (ep.view_s < 0.0 && scan.stamp_s >= ep.t_s - 1e-9 && scan.range_m.size() >= 3)
          ep.view_s = scan.stamp_s + scan.scan_time_s - ep.t_s;
        if (scan.stamp_s >= ep.t_s - 1e-9 && scan.stamp_s + scan.scan_time_s <= ep.t_s + 0.5) {
          ep.fewest_in_view = std::min(ep.fewest_in_view, static_cast<int>(scan.range_m.size()));
        }
      }
      sim.takePoses();
      sim.takeSonar();
    }
    ep.correct_s = right_since < 0.0 ? -1.0 : std::max(0.0, right_since - ep.t_s);
    result.episodes.push_back(ep);
  }
  const auto& stats = loc.stats();
  result.ambiguous_reports = stats.ambiguous_poses;
  result.prior_resolved = stats.prior_resolved;
  result.recoveries = stats.recoveries;
  result.global_matches = stats.global_matches;
  return result;
}

}  // namespace nav_sim
