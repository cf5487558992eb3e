// Helpers shared by the controller tests (controller_test.cpp: the paper mode and the
// options; controller_track_test.cpp: the track mode): the paper's robot, sampled paths,
// the unicycle, and the track-mode drive with its cross-track and limits.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iostream>
#include <vector>

#include "nav_fuzzy/controller.h"
#include "nav_tangent/path.h"
#include "shipped_table.h"

namespace nav_fuzzy::testing {

using Eigen::Vector2d;

inline constexpr double kWheelBase = 0.40;

/// The paper's robot (the shipped worlds' robot section): 0.5 m/s at the rim, 1 m/s^2.
inline ControllerOptions paperRobot(ControllerMode mode = ControllerMode::kPaper) {
  ControllerOptions o;
  o.mode = mode;
  o.max_wheel_speed_mps = 0.5;
  o.max_wheel_accel_mps2 = 1.0;
  o.wheel_base_m = kWheelBase;
  return o;
}

class ControllerTest : public ::testing::Test {
 protected:
  FuzzyEngine* engine_ = &testing::shippedEngine();
  const LookupTable* table_ = &testing::shippedTable();
};

inline std::vector<Vector2d> sampled(const std::vector<Vector2d>& corners, double step) {
  std::vector<Vector2d> out{corners.front()};
  for (size_t i = 1; i < corners.size(); ++i) {
    const Vector2d d = corners[i] - corners[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 1; k <= n; ++k) out.emplace_back(corners[i - 1] + d * k / n);
  }
  return out;
}

/// Line, left quarter arc of radius 0.53 m, line: like a tangent-planner path.
inline std::vector<Vector2d> lineArcLine() {
  std::vector<Vector2d> pts;
  for (int i = 0; i <= 100; ++i) pts.emplace_back(0.01 * i * 1.0, 0.0);
  const Vector2d c(1.0, 0.53);
  for (int i = 1; i <= 83; ++i) {
    const double a = -M_PI / 2 + (M_PI / 2) * i / 83.0;
    pts.emplace_back(c + 0.53 * Vector2d(std::cos(a), std::sin(a)));
  }
  for (int i = 1; i <= 100; ++i) pts.emplace_back(1.53, 0.53 + 0.01 * i);
  return pts;
}

/// The unicycle: `pose` moved by dt_s of the wheel speeds, integrated exactly (an arc).
inline void integrate(Pose2* pose, double left, double right, double dt_s) {
  const double v = 0.5 * (left + right), w = (right - left) / kWheelBase;
  if (std::abs(w) > 1e-9) {
    const double r = v / w;
    pose->x_m += r * (std::sin(pose->yaw_rad + w * dt_s) - std::sin(pose->yaw_rad));
    pose->y_m -= r * (std::cos(pose->yaw_rad + w * dt_s) - std::cos(pose->yaw_rad));
  } else {
    pose->x_m += v * dt_s * std::cos(pose->yaw_rad);
    pose->y_m += v * dt_s * std::sin(pose->yaw_rad);
  }
  pose->yaw_rad += w * dt_s;
}

/// Distance from p to the polyline.
inline double distanceTo(const std::vector<Vector2d>& pts, const Vector2d& p) {
  double best = (pts.front() - p).norm();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vector2d ab = pts[i + 1] - pts[i];
    const double t = std::clamp((p - pts[i]).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (pts[i] + t * ab - p).norm());
  }
  return best;
}

/// The wheels' side of a drive, shared by both drive loops: the commands applied, their
/// largest speed and step between two steps, and when the robot last moved.
struct WheelLog {
  double left = 0.0, right = 0.0;  ///< the speeds applied now, m/s
  double max_wheel_mps = 0.0, max_wheel_step_mps = 0.0;
  double stopped_since = 0.0;  ///< the time of the last step with a wheel moving, s

  /// Applies the command of the step at time t. True once the robot is at rest at the goal:
  /// its time is stopped_since (the controller's goal test waits at rest after the stop).
  bool apply(const Command& c, double t) {
    max_wheel_step_mps =
        std::max({max_wheel_step_mps, std::abs(c.left_mps - left), std::abs(c.right_mps - right)});
    if (c.left_mps != 0.0 || c.right_mps != 0.0 || left != 0.0 || right != 0.0) stopped_since = t;
    left = c.left_mps;
    right = c.right_mps;
    max_wheel_mps = std::max({max_wheel_mps, std::abs(left), std::abs(right)});
    return c.goal_reached && left == 0.0 && right == 0.0;
  }
};

struct TrackRun {
  bool reached = false;
  double time_s = 0.0, limit_s = 0.0;
  double final_error_m = 0.0, cross_track_max_m = 0.0;
  double max_wheel_mps = 0.0, max_wheel_step_mps = 0.0;
  std::vector<Vector2d> trail;  ///< the true position after every step
};

/// What the controller is given for the true pose at the robot's speed (m/s).
using PoseSeen = std::function<Pose2(const Pose2&, double)>;
/// What happens to the true pose before a step (wheel slip), if anything.
using Disturb = std::function<void(Pose2*)>;

/// A unicycle (exact integration of the wheel speeds) driven at 100 Hz; cross-track
/// measured here against the path itself, not taken from the controller. `sees`, if set,
/// is the localization the controller gets instead of the true pose.
inline TrackRun driveTrack(Controller& controller, const std::vector<Vector2d>& path, Pose2 pose,
                           double limit_s, const PoseSeen& sees = nullptr,
                           const Disturb& disturb = nullptr) {
  controller.setPath(path);
  TrackRun run;
  nav_tangent::MotionLimits limits;
  limits.wheel_base_m = kWheelBase;
  limits.max_wheel_speed_mps = controller.options().max_wheel_speed_mps;
  limits.max_wheel_accel_mps2 = controller.options().max_wheel_accel_mps2;
  // The limit of the path, and the turn on the spot to its first direction.
  if (path.size() >= 2) {
    const Vector2d first = path[1] - path[0];
    run.limit_s = nav_tangent::minimumTime(path, limits) +
                  nav_tangent::turnInPlaceTime(
                      nav_world::wrapPi(std::atan2(first.y(), first.x()) - pose.yaw_rad), limits);
  }
  const double dt = 0.01;
  WheelLog wheels;
  for (double t = 0; t < limit_s; t += dt) {
    if (disturb) disturb(&pose);
    const Pose2 seen = sees ? sees(pose, 0.5 * (wheels.left + wheels.right)) : pose;
    if (wheels.apply(controller.step(seen, dt), t)) {
      run.reached = true;
      run.time_s = wheels.stopped_since;
      break;
    }
    integrate(&pose, wheels.left, wheels.right, dt);
    run.trail.emplace_back(pose.x_m, pose.y_m);
    run.cross_track_max_m =
        std::max(run.cross_track_max_m, distanceTo(path, Vector2d(pose.x_m, pose.y_m)));
  }
  run.final_error_m = (Vector2d(pose.x_m, pose.y_m) - path.back()).norm();
  run.max_wheel_mps = wheels.max_wheel_mps;
  run.max_wheel_step_mps = wheels.max_wheel_step_mps;
  return run;
}

inline void report(const char* name, const TrackRun& r) {
  std::cout << name << ": time " << r.time_s << " s (limit " << r.limit_s << " s, x"
            << r.time_s / r.limit_s << "), cross-track max " << r.cross_track_max_m * 1000
            << " mm, final " << r.final_error_m * 1000 << " mm" << std::endl;
}

inline void expectWithinLimits(const TrackRun& r, const ControllerOptions& o) {
  EXPECT_LE(r.max_wheel_mps, o.max_wheel_speed_mps + 1e-12);
  EXPECT_LE(r.max_wheel_step_mps, o.max_wheel_accel_mps2 * 0.01 + 1e-12);
}

/// The path of `segments` sampled 2 cm apart, as the planner publishes it.
inline std::vector<Vector2d> planOf(std::initializer_list<nav_tangent::Segment> segments) {
  nav_tangent::Path p;
  p.segments = segments;
  return p.sample(0.02);
}

}  // namespace nav_fuzzy::testing
