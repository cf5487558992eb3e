// rosrun nav_sim evaluate_localization --world W.yaml [--seeds N] [--duration S] [--speed V]
// [--slip SIGMA] (default: the world's sensors.encoders, as the rest of the odometry)
// [--positioning]
// rosrun nav_sim evaluate_localization --global --world W.yaml [--seeds N] [--rounds R]
//
// The localization evaluation of nav_kalman (ROS-free, as fast as it can): the simulator
// drives the robot open-loop on a circle through the room at constant speed, and the
// localizer (nav_kalman's core, the same code as the nodelet) runs on its encoders and
// NAV200 scans. Per seed it reports the position RMS and max after the first 2 s, the
// heading RMS, and the same for triangulation alone (each scan on its own) and odometry
// alone (dead reckoning from the true start); then runs with the world's disturbances
// (Fig. 7) and reports the recovery times (back under 2 cm for good). One table on stdout.
//
// --positioning: a NAV200 in positioning mode (robot.launch's default): the localizer gets
// the device's own poses (sigma the world's nav200 pose sigma, as the simulator publishes
// them) instead of its reflectors, and the baseline is those poses on their own.
//
// --global: global localization with unlabelled reflectors and no initial pose
// (nav_sim/global_localization_eval.h): per seed, the start at a random pose, then R rounds
// of a 0.3 m / 10 deg jump and a kidnap to a random pose; every episode on a line, then
// the worst figures against issue 19's targets.
#include <nav_kalman/localizer.h>
#include <nav_kalman/triangulation.h>
#include <nav_kalman/world_options.h>
#include <nav_world/common.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "nav_sim/global_localization_eval.h"
#include "nav_sim/simulator.h"

namespace {

struct Result {
  double ekf_rms = 0, ekf_max = 0, ekf_heading_rms = 0;
  double tri_rms = 0, tri_max = 0;
  double odo_rms = 0, odo_max = 0;
  std::vector<double> recovery;
};

using nav_world::kDegPerRad;
using nav_world::kPi;
using nav_world::wrapPi;

Result runOnce(nav_world::World world, unsigned seed, double duration, double speed,
               std::optional<double> slip, bool disturbances, bool positioning) {
  if (!disturbances) world.disturbances.clear();
  world.obstacles.clear();  // open loop: nothing to avoid, nothing to hide reflectors
  // A circle around the room's centre, as large as the room allows.
  const auto& room = world.room;
  const double cx = 0.5 * (room.x_min_m + room.x_max_m), cy = 0.5 * (room.y_min_m + room.y_max_m);
  const double radius = 0.5 * std::min(room.x_max_m - room.x_min_m, room.y_max_m - room.y_min_m) -
                        world.robot.radius_m - 0.15;
  world.start = {cx + radius, cy, kPi / 2};
  nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(world, nav_sim::SimOptions{});
  so.seed = seed;
  if (slip) so.slip_sigma = *slip;
  // The scans carry the world's ids for the triangulation-alone baseline; the localizer gets
  // them without, as from a device without a landmark layout (it associates itself).
  so.nav200_report_ids = true;
  nav_sim::Simulator sim(world, so);
  const double b = world.robot.wheel_base_m;
  const double omega = speed / radius;
  nav_kalman::Localizer loc(nav_kalman::fromWorld(world));
  const auto& lo = loc.options();

  Result r;
  double ekf2 = 0, head2 = 0, tri2 = 0, odo2 = 0;
  long n_ekf = 0, n_tri = 0;
  std::vector<std::pair<double, double>> errors;
  // Odometry alone: the encoders' odometry started at the true start pose.
  const nav_sim::Pose2 start = sim.truth();
  const double dt = 0.01;
  for (double t = 0; t < duration; t += dt) {
    // Accelerate within the limit, then hold the circle.
    const double v = std::min(speed, t * world.robot.max_wheel_accel_mps2 * 0.9);
    sim.command(v - 0.5 * b * omega * v / speed, v + 0.5 * b * omega * v / speed);
    sim.step(dt);
    const auto truth = sim.truth();
    for (const auto& w : sim.takeWheels()) {
      loc.addWheels({w.t_s, w.left_rad, w.right_rad, w.left_radps, w.right_radps});
      if (loc.initialized() && w.t_s >= 2.0) {
        const auto& s = loc.ekf().state();
        const double e = std::hypot(s(0) - truth.x, s(1) - truth.y);
        errors.emplace_back(w.t_s, e);
        ekf2 += e * e;
        head2 += std::pow(wrapPi(s(2) - truth.yaw) * kDegPerRad, 2);
        r.ekf_max = std::max(r.ekf_max, e);
        ++n_ekf;
        // Odometry alone.
        const double c = std::cos(start.yaw), sn = std::sin(start.yaw);
        const double ox = start.x + c * w.odom.x - sn * w.odom.y,
                     oy = start.y + sn * w.odom.x + c * w.odom.y;
        const double eo = std::hypot(ox - truth.x, oy - truth.y);
        odo2 += eo * eo;
        r.odo_max = std::max(r.odo_max, eo);
      }
    }
    for (const auto& p : sim.takePoses()) {
      if (!positioning || p.quality == 0) continue;  // quality 0: the device has no position
      nav_kalman::SensorPose pose;
      pose.t_s = p.t_s;
      pose.pose = Eigen::Vector3d(p.sensor.x, p.sensor.y, p.sensor.yaw);
      const double sxy = so.nav200_pose_sigma_m, syaw = so.nav200_pose_sigma_rad;
      pose.covariance = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
      loc.addSensorPose(pose);
      // The device's poses on their own (base_link from nav200_link), against the truth now.
      if (sim.time() >= 2.0) {
        const Eigen::Vector3d base = nav_kalman::basePoseFromSensor(pose.pose, lo.mount);
        const double e = std::hypot(base(0) - truth.x, base(1) - truth.y);
        tri2 += e * e;
        r.tri_max = std::max(r.tri_max, e);
        ++n_tri;
      }
    }
    for (const auto& s : sim.takeScans()) {
      if (positioning) continue;
      loc.addScan(
          {s.stamp_s, s.scan_time_s, s.range_m, s.bearing_rad, std::vector<int>(s.id.size(), -1)});
      // Triangulation alone, against the truth at the scan's end (now, within 10 ms).
      std::vector<nav_kalman::MatchedObservation> obs;
      for (size_t i = 0; i < s.range_m.size(); ++i) {
        const auto it = lo.reflectors.find(s.id[i]);
        if (it != lo.reflectors.end()) obs.push_back({it->second, s.range_m[i], s.bearing_rad[i]});
      }
      const auto tri = nav_kalman::triangulate(obs, lo.mount, lo.range_sigma_fraction,
                                               lo.range_sigma_min_m, lo.bearing_sigma_rad);
      if (tri && sim.time() >= 2.0) {
        const double e = std::hypot(tri->pose(0) - truth.x, tri->pose(1) - truth.y);
        tri2 += e * e;
        r.tri_max = std::max(r.tri_max, e);
        ++n_tri;
      }
    }
    sim.takeSonar();
    sim.takeLaser();
  }
  r.ekf_rms = std::sqrt(ekf2 / static_cast<double>(std::max(1L, n_ekf)));
  r.ekf_heading_rms = std::sqrt(head2 / static_cast<double>(std::max(1L, n_ekf)));
  r.odo_rms = std::sqrt(odo2 / static_cast<double>(std::max(1L, n_ekf)));
  r.tri_rms = std::sqrt(tri2 / static_cast<double>(std::max(1L, n_tri)));
  for (const auto& d : world.disturbances) {
    double last_bad = -1;
    for (const auto& [t, e] : errors) {
      if (t >= d.t_s && t <= d.t_s + 20 && e >= 0.02) last_bad = t;
    }
    r.recovery.push_back(last_bad < 0 ? 0.0 : last_bad - d.t_s);
  }
  return r;
}

int runGlobal(const nav_world::World& world, const std::string& path, int seeds, int rounds,
              std::optional<double> slip) {
  std::printf(
      "world %s, %d seeds, unlabelled reflectors, no initial pose; per seed the start, "
      "then %d x (0.3 m / 10 deg jump, kidnap), 4 s each\n",
      path.c_str(), seeds, rounds);
  std::printf("%-5s %-7s %8s | %8s %8s %10s | %12s %8s | %s\n", "seed", "event", "t s", "view s",
              "pose s", "right s", "overconf. s", "max m", "fewest in view");
  double worst_start = 0, worst_jump = 0, worst_kidnap = 0, worst_overconfident = -1;
  int never = 0;
  long ambiguous = 0, prior_resolved = 0;
  int jumps = 0, jumps_missed = 0, jumps_missed_unseen = 0, kidnaps = 0, kidnaps_missed = 0;
  double grace = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    nav_sim::GlobalEvalOptions o;
    o.seed = static_cast<unsigned>(seed);
    o.rounds = rounds;
    o.slip_sigma = slip;
    const auto r = nav_sim::evaluateGlobalLocalization(world, o);
    grace = 2.0 * r.scan_period_s;
    ambiguous += r.ambiguous_reports;
    prior_resolved += r.prior_resolved;
    for (const auto& e : r.episodes) {
      std::printf("%-5d %-7s %8.2f | %8.3f %8.3f %10.3f | %12.3f %8.3f | %d\n", seed,
                  nav_sim::toString(e.kind), e.t_s, e.view_s, e.first_pose_s, e.correct_s,
                  e.overconfident_s, e.max_error_m, e.fewest_in_view);
      if (e.correct_s < 0) ++never;
      switch (e.kind) {
        case nav_sim::EpisodeResult::Kind::kStart:
          worst_start = std::max(worst_start, e.correct_s - e.view_s);
          break;
        case nav_sim::EpisodeResult::Kind::kJump:
          worst_jump = std::max(worst_jump, e.correct_s);
          ++jumps;
          if (e.correct_s < 0 || e.correct_s > 0.5) {
            ++jumps_missed;
            if (e.fewest_in_view < 3) ++jumps_missed_unseen;
          }
          break;
        case nav_sim::EpisodeResult::Kind::kKidnap:
          worst_kidnap = std::max(worst_kidnap, e.correct_s);
          ++kidnaps;
          if (e.correct_s < 0 || e.correct_s > 2.0) ++kidnaps_missed;
          break;
      }
      worst_overconfident = std::max(worst_overconfident, e.overconfident_s);
    }
  }
  std::printf(
      "\nright within 2 cm / 1 deg: start %.3f s after the first scan with 3 reflectors "
      "(target 1 s), jump %.3f s (target 0.5 s), kidnap %.3f s (target 2 s); never "
      "right: %d episode(s)\n",
      worst_start, worst_jump, worst_kidnap, never);
  std::printf(
      "overconfident (error > 10 cm, 3 sigma < 10 cm): last %.3f s after an event "
      "(negative: never; allowed: %.3f s, two scans); KALMAN_AMBIGUOUS_POSE %ld "
      "times (%ld decided by the estimate)\n",
      worst_overconfident, grace, ambiguous, prior_resolved);
  std::printf(
      "jumps over 0.5 s: %d of %d (%d of them with fewer than 3 reflectors in a scan of those "
      "0.5 s); kidnaps over 2 s: %d of %d\n",
      jumps_missed, jumps, jumps_missed_unseen, kidnaps_missed, kidnaps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string world_path;
  int seeds = 10, rounds = 3;
  bool global = false, positioning = false;
  double duration = 300.0, speed = 0.45;
  std::optional<double> slip;  // the world's (sensors.encoders) unless given
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--world" && i + 1 < argc)
      world_path = argv[++i];
    else if (a == "--seeds" && i + 1 < argc)
      seeds = std::stoi(argv[++i]);
    else if (a == "--duration" && i + 1 < argc)
      duration = std::stod(argv[++i]);
    else if (a == "--speed" && i + 1 < argc)
      speed = std::stod(argv[++i]);
    else if (a == "--slip" && i + 1 < argc)
      slip = std::stod(argv[++i]);
    else if (a == "--global")
      global = true;
    else if (a == "--positioning")
      positioning = true;
    else if (a == "--rounds" && i + 1 < argc)
      rounds = std::stoi(argv[++i]);
    else {
      std::cerr << "evaluate_localization: usage: --world W.yaml [--seeds N] [--duration S] "
                   "[--speed V] [--slip SIGMA] [--positioning] [--global [--rounds R]]"
                << std::endl;
      return 2;
    }
  }
  try {
    using namespace nav_world;
    const World world = loadWorld(
        world_path,
        kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
        kStart | kGoal | kDisturbances | kObstacles);
    if (global) return runGlobal(world, world_path, seeds, rounds, slip);
    const nav_sim::SimOptions odometry = nav_sim::simOptionsFromWorld(world, {});
    std::printf(
        "world %s, %d seeds, %.0f s each at %.2f m/s on a circle, NAV200 %.0f Hz, +-%.1f %% range, "
        "+-%.2f deg bearing, wheel slip sigma %.3f per ms, left wheel radius %+.2f %%, %d "
        "ticks per turn%s\n",
        world_path.c_str(), seeds, duration, speed, world.nav200->rate_hz,
        world.nav200->range_noise_pct, world.nav200->bearing_noise_deg,
        slip.value_or(odometry.slip_sigma), 100.0 * odometry.left_wheel_radius_error,
        world.robot.encoder_ticks_per_rev,
        positioning ? "; positioning mode: the NAV200's own poses (tri: those poses alone)" : "");
    std::printf("%-6s %10s %10s %10s | %10s %10s | %10s %10s", "seed", "ekf rms mm", "ekf max mm",
                "head rms", "tri rms mm", "tri max mm", "odo rms mm", "odo max mm");
    if (!world.disturbances.empty()) std::printf(" | recovery s");
    std::printf("\n");
    double sum_rms = 0, worst_max = 0, sum_head = 0, sum_tri = 0, sum_odo = 0;
    std::vector<double> worst_recovery(world.disturbances.size(), 0.0);
    for (int seed = 1; seed <= seeds; ++seed) {
      const Result clean =
          runOnce(world, static_cast<unsigned>(seed), duration, speed, slip, false, positioning);
      std::printf("%-6d %10.3f %10.3f %10.4f | %10.2f %10.2f | %10.1f %10.1f", seed,
                  clean.ekf_rms * 1e3, clean.ekf_max * 1e3, clean.ekf_heading_rms,
                  clean.tri_rms * 1e3, clean.tri_max * 1e3, clean.odo_rms * 1e3,
                  clean.odo_max * 1e3);
      if (!world.disturbances.empty()) {
        const Result dist =
            runOnce(world, static_cast<unsigned>(seed), duration, speed, slip, true, positioning);
        std::printf(" |");
        for (size_t i = 0; i < dist.recovery.size(); ++i) {
          std::printf(" %.3f", dist.recovery[i]);
          worst_recovery[i] = std::max(worst_recovery[i], dist.recovery[i]);
        }
      }
      std::printf("\n");
      sum_rms += clean.ekf_rms;
      worst_max = std::max(worst_max, clean.ekf_max);
      sum_head += clean.ekf_heading_rms;
      sum_tri += clean.tri_rms;
      sum_odo += clean.odo_rms;
    }
    std::printf(
        "\nEKF: mean RMS %.3f mm, worst max %.3f mm, mean heading RMS %.4f deg (targets: 3 mm, 10 "
        "mm, 0.2 deg)\n",
        sum_rms / seeds * 1e3, worst_max * 1e3, sum_head / seeds);
    std::printf("triangulation alone: mean RMS %.2f mm; odometry alone: mean RMS %.1f mm\n",
                sum_tri / seeds * 1e3, sum_odo / seeds * 1e3);
    for (size_t i = 0; i < worst_recovery.size(); ++i) {
      std::printf("disturbance %zu at %.0f s: worst recovery %.3f s (target 0.5 s, paper 2 s)\n", i,
                  world.disturbances[i].t_s, worst_recovery[i]);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "evaluate_localization: " << e.what() << std::endl;
    return 1;
  }
}
