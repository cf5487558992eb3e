#include "nav_fuzzy/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nav_world/common.h>

namespace nav_fuzzy {
namespace {

using nav_world::kPi;
using nav_world::wrapPi;

double limitStep(double target, double current, double max_step) {
  return current + std::clamp(target - current, -max_step, max_step);
}

}  // namespace

void ControllerOptions::validate() const {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("controller option " + what);
  };
  check(std::isfinite(max_wheel_speed_mps) && max_wheel_speed_mps > 0.0,
        "max_wheel_speed_mps must be > 0");
  check(std::isfinite(max_wheel_accel_mps2) && max_wheel_accel_mps2 > 0.0,
        "max_wheel_accel_mps2 must be > 0");
  check(std::isfinite(lookahead_m) && lookahead_m > 0.0, "lookahead_m must be > 0");
  check(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, "goal_tolerance_m must be > 0");
  check(std::isfinite(stop_distance_m) && stop_distance_m > 0.0 &&
            stop_distance_m <= goal_tolerance_m,
        "stop_distance_m must be in (0, goal_tolerance_m]");
}

double paperHeadingError(double ros_error_rad) { return -wrapPi(ros_error_rad) * 180.0 / kPi; }

Controller::Controller(LookupTable table, ControllerOptions options)
    : table_(std::move(table)), options_(options) {
  options_.validate();
  if (!(table_.maxValue() > 0.0)) throw ConfigError("the look-up table is zero everywhere");
}

void Controller::setPath(const std::vector<Eigen::Vector2d>& points) {
  points_ = points;
  s_.assign(points_.size(), 0.0);
  for (size_t i = 1; i < points_.size(); ++i)
    s_[i] = s_[i - 1] + (points_[i] - points_[i - 1]).norm();
  index_ = 0;
  progress_m_ = 0.0;
  reached_ = false;
}

Eigen::Vector2d Controller::pointAt(double s) const {
  if (points_.size() == 1) return points_.back();
  if (s >= s_.back()) {
    // Beyond the end: on along the direction of the last segment.
    const Eigen::Vector2d d = points_.back() - points_[points_.size() - 2];
    const double len = d.norm();
    return len > 0.0 ? Eigen::Vector2d(points_.back() + d / len * (s - s_.back())) : points_.back();
  }
  size_t i = index_;
  while (i + 1 < points_.size() && s_[i + 1] < s) ++i;
  const double len = s_[i + 1] - s_[i];
  const double t = len > 0.0 ? (s - s_[i]) / len : 0.0;
  return points_[i] + t * (points_[i + 1] - points_[i]);
}

Command Controller::decelerate(double dt_s) {
  const double max_step = options_.max_wheel_accel_mps2 * dt_s;
  left_ = limitStep(0.0, left_, max_step);
  right_ = limitStep(0.0, right_, max_step);
  Command c;
  c.left_mps = left_;
  c.right_mps = right_;
  c.goal_reached = reached_;
  return c;
}

Command Controller::stop() {
  left_ = right_ = 0.0;
  Command c;
  c.goal_reached = reached_;
  return c;
}

Command Controller::step(const Pose2& pose, double dt_s) {
  if (points_.empty() || !std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) ||
      !std::isfinite(pose.yaw_rad) || !(dt_s > 0.0)) {
    return stop();
  }
  if (reached_) return decelerate(dt_s);
  const Eigen::Vector2d p(pose.x_m, pose.y_m);
  Command c;
  c.active = true;

  // (1) Progress: project onto the path, searching forward from the last segment over
  //     a window of a metre (a path that comes back near itself is not skipped ahead).
  double best = std::numeric_limits<double>::infinity();
  const double window_end = progress_m_ + 1.0;
  for (size_t i = index_; i + 1 < points_.size() && s_[i] <= window_end; ++i) {
    const Eigen::Vector2d ab = points_[i + 1] - points_[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - points_[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (points_[i] + t * ab - p).norm();
    if (d < best) {
      best = d;
      index_ = i;
      progress_m_ = std::max(progress_m_, s_[i] + t * std::sqrt(len2));
    }
  }
  if (points_.size() == 1) best = (p - points_[0]).norm();
  c.cross_track_m = best;

  // (2) D_G: path length left, and the goal test: brake into the goal (reached once the
  //     braking distance at the current speed, plus stop_distance_m, covers what is
  //     left), or stop when passing it within goal_tolerance_m.
  const Eigen::Vector2d goal = points_.back();
  const double to_goal = (goal - p).norm();
  c.d_g_m = std::max(s_.back() - progress_m_, to_goal);
  const Eigen::Vector2d heading(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  const bool goal_behind = (goal - p).dot(heading) <= 0.0;
  const double v = std::max(0.0, 0.5 * (left_ + right_));
  const double braking_m = v * v / (2.0 * options_.max_wheel_accel_mps2);
  const bool near_end = c.d_g_m <= options_.goal_tolerance_m + braking_m;
  if (near_end && ((!goal_behind && to_goal <= options_.stop_distance_m + braking_m) ||
                   (goal_behind && to_goal <= options_.goal_tolerance_m))) {
    reached_ = true;
    return decelerate(dt_s);
  }

  // (3) theta_E: heading to the look-ahead point, in the paper's sign. Within the last
  //     look-ahead distance the point runs on along the final direction, past the goal,
  //     so the robot lines up with the last segment instead of circling the goal point.
  const Eigen::Vector2d target = pointAt(progress_m_ + options_.lookahead_m);
  const Eigen::Vector2d to_target = target - p;
  const double desired = std::atan2(to_target.y(), to_target.x());
  c.theta_e_deg = paperHeadingError(desired - pose.yaw_rad);

  // (4) The table, scaled so that its largest value is the maximum wheel speed.
  const WheelFractions f = table_.lookup(c.theta_e_deg, c.d_g_m);
  const double scale = options_.max_wheel_speed_mps / table_.maxValue();

  // (5) Acceleration limit per wheel.
  const double max_step = options_.max_wheel_accel_mps2 * dt_s;
  left_ = limitStep(f.left * scale, left_, max_step);
  right_ = limitStep(f.right * scale, right_, max_step);
  c.left_mps = left_;
  c.right_mps = right_;
  return c;
}

}  // namespace nav_fuzzy
