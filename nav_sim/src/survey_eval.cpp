// rosrun nav_sim survey_eval --world W.yaml [--seeds N] [--duration S] [--offset M]
//   [--anchors ID,ID[,ID]] [--speed V] [--path perimeter|eight] [--margin M]
//
// The reflector survey's evaluation (issue 22's targets; ROS-free, nav_kalman's survey core
// as survey_reflectors runs it): per seed the simulator drives a figure eight through the
// room for --duration s (obstacles cleared; round a rounded rectangle --margin m, default 0.5,
// inside the walls, or a figure eight, steered on the true pose) with realistic odometry; the
// survey starts from the world's map with every reflector but the anchors moved --offset m in a
// random direction, from a start pose 2 cm / 1 deg off the truth, and its positions are
// compared with the simulator's true ones. Then the localizer (nav_kalman's core) runs on a
// second drive (a circle, another seed) once on the true map and once on the surveyed one.
// Targets: every reflector within 2 mm; the localizer's position RMS over all the seeds'
// drives on the surveyed maps within 10 % of its RMS on the true map. One line per seed,
// then the totals; exit 2 if a target is missed.
#include <nav_kalman/localizer.h>
#include <nav_kalman/survey.h>
#include <nav_kalman/world_options.h>
#include <nav_world/common.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "nav_sim/simulator.h"

namespace {

using nav_world::kPi;

struct Drive {
  std::vector<nav_kalman::WheelSample> wheels;
  std::vector<nav_kalman::ReflectorScan> scans;
  nav_sim::Pose2 start;
};

nav_kalman::WheelSample sample(const nav_sim::WheelState& w) {
  return {w.t_s, w.left_rad, w.right_rad, w.left_radps, w.right_radps};
}

/// The survey drive: round `path` (closed, map) again and again at `speed`, steered by
/// pure pursuit on the true pose (the robot's own navigation would steer it).
Drive follow(const nav_world::World& world, const std::vector<Eigen::Vector2d>& path,
             double start_yaw, unsigned seed, double duration, double speed) {
  nav_world::World w = world;
  w.obstacles.clear();
  w.disturbances.clear();
  w.start = {path[0].x(), path[0].y(), start_yaw};
  nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(w, nav_sim::SimOptions{});
  so.seed = seed;
  so.nav200_report_ids = false;
  nav_sim::Simulator sim(w, so);
  Drive d;
  d.start = sim.truth();
  const double b = w.robot.wheel_base_m, lookahead = 0.4, dt = 0.01;
  size_t target = 1;
  for (double t = 0; t < duration; t += dt) {
    const auto x = sim.truth();
    const Eigen::Vector2d here(x.x, x.y);
    while ((path[target % path.size()] - here).norm() < lookahead) ++target;
    const Eigen::Vector2d aim = path[target % path.size()] - here;
    const double alpha = nav_world::wrapPi(std::atan2(aim.y(), aim.x()) - x.yaw);
    const double v = std::min(speed, (t + dt) * w.robot.max_wheel_accel_mps2 * 0.9);
    const double omega = 2.0 * v * std::sin(alpha) / lookahead;
    sim.command(v - 0.5 * b * omega, v + 0.5 * b * omega);
    sim.step(dt);
    for (const auto& ws : sim.takeWheels()) d.wheels.push_back(sample(ws));
    for (const auto& s : sim.takeScans())
      d.scans.push_back({s.stamp_s, s.scan_time_s, s.range_m, s.bearing_rad, s.id});
    sim.takePoses();
    sim.takeSonar();
    sim.takeLaser();
  }
  return d;
}

/// The drive's path, 5 cm apart: "eight" (a figure eight through the room's centre, its
/// loops as large as the room allows) or "perimeter" (a rounded rectangle `margin` m
/// inside the walls, counter-clockwise).
std::vector<Eigen::Vector2d> surveyPath(const nav_world::World& w, const std::string& kind,
                                        double margin, double* start_yaw) {
  const auto& room = w.room;
  const double cx = 0.5 * (room.x_min_m + room.x_max_m), cy = 0.5 * (room.y_min_m + room.y_max_m);
  std::vector<Eigen::Vector2d> eight, perimeter;
  const double rad = std::min(0.25 * (room.x_max_m - room.x_min_m) - 0.5 * w.robot.radius_m,
                              0.5 * (room.y_max_m - room.y_min_m) - w.robot.radius_m - 0.2);
  const int n = static_cast<int>(2 * kPi * rad / 0.05);
  for (int i = 0; i < n; ++i) {  // the left loop (centre cx - rad), from the middle, north
    const double a = 2 * kPi * i / n;
    eight.emplace_back(cx - rad + rad * std::cos(a), cy + rad * std::sin(a));
  }
  for (int i = 0; i < n; ++i) {  // the right loop, clockwise
    const double a = kPi - 2 * kPi * i / n;
    eight.emplace_back(cx + rad + rad * std::cos(a), cy + rad * std::sin(a));
  }
  const double x0 = room.x_min_m + margin, x1 = room.x_max_m - margin;
  const double y0 = room.y_min_m + margin, y1 = room.y_max_m - margin, rc = 0.5;
  auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int k = std::max(1, static_cast<int>((b - a).norm() / 0.05));
    for (int i = 0; i < k; ++i) perimeter.emplace_back(a + (b - a) * i / k);
  };
  auto arc = [&](Eigen::Vector2d c, double a0) {
    for (int i = 0; i < 16; ++i) {
      const double a = a0 + 0.5 * kPi * i / 16;
      perimeter.emplace_back(c.x() + rc * std::cos(a), c.y() + rc * std::sin(a));
    }
  };
  // Counter-clockwise from the middle of the bottom side.
  line({cx, y0}, {x1 - rc, y0});
  arc({x1 - rc, y0 + rc}, -0.5 * kPi);
  line({x1, y0 + rc}, {x1, y1 - rc});
  arc({x1 - rc, y1 - rc}, 0.0);
  line({x1 - rc, y1}, {x0 + rc, y1});
  arc({x0 + rc, y1 - rc}, 0.5 * kPi);
  line({x0, y1 - rc}, {x0, y0 + rc});
  arc({x0 + rc, y0 + rc}, kPi);
  line({x0 + rc, y0}, {cx, y0});
  if (kind == "eight") {
    *start_yaw = kPi / 2;
    return eight;
  }
  *start_yaw = 0.0;
  return perimeter;
}

/// The localizer's position RMS after 2 s on a circle drive, on `map`.
double localizerRms(const nav_world::World& world, const std::map<int, Eigen::Vector2d>& map,
                    unsigned seed, double duration) {
  nav_world::World w = world;
  w.obstacles.clear();
  w.disturbances.clear();
  const auto& room = w.room;
  const double cx = 0.5 * (room.x_min_m + room.x_max_m), cy = 0.5 * (room.y_min_m + room.y_max_m);
  const double radius = 0.5 * std::min(room.x_max_m - room.x_min_m, room.y_max_m - room.y_min_m) -
                        w.robot.radius_m - 0.15;
  w.start = {cx + radius, cy, kPi / 2};
  nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(w, nav_sim::SimOptions{});
  so.seed = seed;
  nav_sim::Simulator sim(w, so);
  nav_kalman::LocalizerOptions lo = nav_kalman::fromWorld(w);
  lo.reflectors = map;
  nav_kalman::Localizer loc(lo);
  const double b = w.robot.wheel_base_m, speed = 0.4, omega = speed / radius;
  double e2 = 0;
  long n = 0;
  for (double t = 0; t < duration; t += 0.01) {
    const double v = std::min(speed, t * w.robot.max_wheel_accel_mps2 * 0.9);
    sim.command(v - 0.5 * b * omega * v / speed, v + 0.5 * b * omega * v / speed);
    sim.step(0.01);
    const auto truth = sim.truth();
    for (const auto& ws : sim.takeWheels()) {
      loc.addWheels(sample(ws));
      if (loc.initialized() && ws.t_s >= 2.0) {
        const auto& s = loc.ekf().state();
        e2 += std::pow(s(0) - truth.x, 2) + std::pow(s(1) - truth.y, 2);
        ++n;
      }
    }
    for (const auto& s : sim.takeScans())
      loc.addScan({s.stamp_s, s.scan_time_s, s.range_m, s.bearing_rad, s.id});
    sim.takePoses();
    sim.takeSonar();
    sim.takeLaser();
  }
  return n ? std::sqrt(e2 / static_cast<double>(n)) : INFINITY;
}

int usage() {
  std::cerr << "usage: survey_eval --world W.yaml [--seeds N] [--duration S] [--offset M] "
               "[--anchors ID,ID[,ID]] [--speed V] [--path perimeter|eight] [--margin M]\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string world_path, anchors_arg = "1,5", path_kind = "perimeter";
  // 0.5 m: the robot (0.3 m radius) 0.2 m off the walls, close past every reflector. The
  // accuracy depends on it: 10 seeds, the localizer on the surveyed map 1.070 x at 0.5 m,
  // 1.123 x at 0.7 m (nav_kalman/README.md, "Surveying the reflectors").
  double margin = 0.5;
  int seeds = 10;
  double duration = 120.0, offset = 0.3, speed = 0.4;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--world")
        world_path = next();
      else if (a == "--seeds")
        seeds = std::stoi(next());
      else if (a == "--duration")
        duration = std::stod(next());
      else if (a == "--offset")
        offset = std::stod(next());
      else if (a == "--anchors")
        anchors_arg = next();
      else if (a == "--speed")
        speed = std::stod(next());
      else if (a == "--path")
        path_kind = next();
      else if (a == "--margin")
        margin = std::stod(next());
      else
        return usage();
    } catch (const std::exception& e) {
      std::cerr << "survey_eval: " << a << ": " << e.what() << "\n";
      return usage();
    }
  }
  if (world_path.empty() || seeds < 1 || !(duration > 10) || !(offset >= 0) || !(speed > 0))
    return usage();
  nav_world::World world;
  try {
    using namespace nav_world;
    world = loadWorld(
        world_path,
        kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
        kStart | kGoal | kDisturbances | kObstacles);
  } catch (const std::exception& e) {
    std::cerr << "survey_eval: " << e.what() << "\n";
    return 1;
  }
  std::set<int> anchors;
  {
    std::stringstream ss(anchors_arg);
    std::string tok;
    while (std::getline(ss, tok, ',')) anchors.insert(std::stoi(tok));
  }
  std::map<int, Eigen::Vector2d> truth;
  for (const auto& r : world.reflectors) truth[r.id] = r.position_m;
  const nav_kalman::LocalizerOptions lo = nav_kalman::fromWorld(world);
  const nav_kalman::SurveyOptions so = nav_kalman::surveyOptionsFrom(lo);

  if (path_kind != "eight" && path_kind != "perimeter") return usage();
  double start_yaw = 0.0;
  const auto path = surveyPath(world, path_kind, margin, &start_yaw);
  std::printf(
      "survey_eval: %s, %d seeds, a %.0f s drive (%s) at %.2f m/s, the map %.2f m off "
      "but anchors %s; the localizer on a 60 s circle\n",
      world_path.c_str(), seeds, duration, path_kind.c_str(), speed, offset, anchors_arg.c_str());
  std::printf("%4s %9s %9s %9s %9s %8s %9s %9s %7s\n", "seed", "worst_mm", "rms_mm", "sigma_mm",
              "chi2_red", "outlier", "loc_true", "loc_surv", "ratio");
  double worst = 0, worst_ratio = 0, true2 = 0, surv2 = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const Drive d = follow(world, path, start_yaw, static_cast<unsigned>(seed), duration, speed);
    nav_kalman::SurveyInput in;
    in.wheels = d.wheels;
    in.scans = d.scans;
    in.anchors = anchors;
    std::mt19937 rng(1000u + static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::normal_distribution<double> n01(0.0, 1.0);
    for (const auto& [id, p] : truth) {
      const double a = angle(rng);
      in.start_map[id] =
          anchors.count(id)
              ? p
              : Eigen::Vector2d(p + offset * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    in.start_pose = {d.start.x + 0.02 * n01(rng), d.start.y + 0.02 * n01(rng),
                     d.start.yaw + 1.0 * kPi / 180 * n01(rng)};
    nav_kalman::SurveyResult res;
    try {
      res = nav_kalman::survey(in, so);
    } catch (const std::exception& e) {
      std::printf("%4d survey failed: %s\n", seed, e.what());
      worst = INFINITY;
      continue;
    }
    double w = 0, e2 = 0, sig = 0;
    int n = 0;
    std::map<int, Eigen::Vector2d> surveyed;
    for (const auto& r : res.reflectors) {
      surveyed[r.id] = r.position;
      if (r.anchor) continue;
      const auto t = truth.find(r.id);
      const double e = t == truth.end() ? INFINITY : (r.position - t->second).norm();
      w = std::max(w, e);
      e2 += e * e;
      sig = std::max(sig, std::sqrt(r.covariance.trace()));
      ++n;
    }
    const double loc_true = localizerRms(world, truth, 100u + seed, 60.0);
    const double loc_surv = localizerRms(world, surveyed, 100u + seed, 60.0);
    const double ratio = loc_surv / loc_true;
    worst = std::max(worst, w);
    worst_ratio = std::max(worst_ratio, ratio);
    true2 += loc_true * loc_true;
    surv2 += loc_surv * loc_surv;
    std::printf("%4d %9.3f %9.3f %9.3f %9.3f %8d %9.3f %9.3f %7.3f\n", seed, 1000 * w,
                1000 * std::sqrt(e2 / std::max(1, n)), 1000 * sig, res.reduced_chi2, res.outliers,
                1000 * loc_true, 1000 * loc_surv, ratio);
    std::fflush(stdout);
  }
  // The localizer's accuracy: its position RMS over all the seeds' drives (one seed's
  // RMS moves by +-13 % with the seed on the true map alone; the worst seed's ratio is
  // shown beside it).
  const double ratio = std::sqrt(surv2 / true2);
  const bool ok = worst <= 0.002 && ratio <= 1.10;
  std::printf(
      "worst reflector %.3f mm (target 2 mm); the localizer's RMS over the seeds %.3f mm "
      "on the surveyed map, %.3f mm on the true one: %.3f x (target 1.10; worst seed "
      "%.3f x): %s\n",
      1000 * worst, 1000 * std::sqrt(surv2 / seeds), 1000 * std::sqrt(true2 / seeds), ratio,
      worst_ratio, ok ? "targets met" : "TARGET MISSED");
  return ok ? 0 : 2;
} catch (const std::exception& e) {
  std::cerr << "survey_eval: " << e.what() << "\n";
  return 1;
}
