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

/// track: the least speed asked for while a stop is still ahead (m/s), so that the last
/// millimetres before a corner or the goal (where the profile's speed goes to 0) and the
/// first ones after a stop are driven, not crept forever.
constexpr double kCreepMps = 0.02;
/// track: a corner counts as reached within this distance along the plan (m).
constexpr double kCornerArriveM = 0.002;
/// track: the share of the wheels' acceleration the turn on the spot brakes with: the
/// braking curve sampled at the control rate needs some room, or the turn overshoots.
constexpr double kTurnBrakeShare = 0.9;
/// track: the share of the wheels' acceleration the last braking into a stop (a corner,
/// the goal) asks for: motors lag their commands, and braking at the full limit then
/// overshoots the stop.
constexpr double kStopBrakeShare = 0.8;
/// track: how far ahead (s at the current speed) the curvature is fed forward: about
/// half the time the wheels take to change to an arc's speeds at the acceleration limit.
constexpr double kCurvaturePreviewS = 0.1;
/// track: moving with the plan's direction further off the heading than this (rad), the
/// robot brakes to a stop and turns on the spot rather than steering round: an arc at
/// 0.4 m/s on wheels within 0.5 m/s swings out about 0.2 m (1 - cos) sideways, 2 cm at
/// 0.45 rad. Only a pose jump (a kidnapped robot found again) or a replan that could not
/// start along the heading puts it there.
constexpr double kBrakeToTurnRad = 0.45;
/// track: ... and moving slower than this (m/s), already from corner_rad off: braking
/// takes at most 5 mm (at 1 m/s^2), less than steering round while speeding up (29 mm at
/// 0.3 rad from 0.05 m/s on the unicycle). The replanner plans without a lead-in below
/// 0.05 m/s, so a replan as the robot moves off can point anywhere.
constexpr double kSlowMps = 0.1;
/// track: the robot farther than this (m) from the plan's point at its progress is put
/// back on the plan where it is (Controller::rejoin): the progress only moves forward
/// otherwise, and a pose that jumped back along the plan (wheel slip found by the
/// localizer, Fig. 7's 0.3 m) left it ahead of the robot, at a corner the robot then
/// turned at 0.3 m short of and drove off from beside its plan. The planner replans
/// from a pose that jumps as far off the plan (nav_tangent's MotionTracker::kJumpM).
constexpr double kRejoinM = 0.1;
/// track: D_G for the corrections' look-up: far from the goal (the table clamps it).
constexpr double kFarM = 1e6;
/// Both: after braking into the goal, the commands at zero this long (s) before the goal
/// test is made on the pose at rest: the motors' lag and the localizer's settle in it.
constexpr double kSettleS = 0.3;

}  // namespace

std::optional<ControllerMode> modeFromString(const std::string& name) {
  if (name == "track") return ControllerMode::kTrack;
  if (name == "paper") return ControllerMode::kPaper;
  return std::nullopt;
}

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
  if (mode == ControllerMode::kTrack) {
    check(std::isfinite(wheel_base_m) && wheel_base_m > 0.0,
          "wheel_base_m must be > 0 in track mode");
    check(corner_rad > 0.0 && corner_rad < kPi, "corner_rad must be in (0, pi)");
    check(turn_tolerance_rad > 0.0 && turn_tolerance_rad < 0.2,
          "turn_tolerance_rad must be in (0, 0.2)");
    check(profile_margin > 0.0 && profile_margin <= 1.0, "profile_margin must be in (0, 1]");
  }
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
  stopping_ = false;
  stopped_s_ = 0.0;
  profile_.clear();
  turning_ = false;
  settling_ = false;
  next_corner_ = 0;
  passed_corner_ = std::numeric_limits<size_t>::max();
  if (options_.mode == ControllerMode::kTrack && points_.size() >= 2) {
    nav_tangent::MotionLimits limits;
    limits.wheel_base_m = options_.wheel_base_m;
    limits.max_wheel_speed_mps = options_.max_wheel_speed_mps * options_.profile_margin;
    limits.max_wheel_accel_mps2 = options_.max_wheel_accel_mps2 * options_.profile_margin;
    // The braking envelope only; speeding up is the acceleration limit's, in time (a plan
    // taken over while moving goes on at the current speed; after a corner, or put back
    // behind one by a disturbance, the robot speeds up from where it really is instead
    // of creeping until its progress along the plan moves).
    profile_ = nav_tangent::speedProfile(points_, limits, options_.corner_rad,
                                         limits.max_wheel_speed_mps, false);
  }
  while (next_corner_ < profile_.size() && profile_[next_corner_].turn_rad == 0.0) {
    ++next_corner_;
  }
}

double Controller::profileSpeed(double s) const {
  if (profile_.empty()) return 0.0;
  if (s >= profile_.back().s_m) return 0.0;
  if (s <= 0.0) return profile_.front().speed_mps;
  const auto it = std::upper_bound(profile_.begin(), profile_.end(), s,
                                   [](double v, const auto& q) { return v < q.s_m; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double f = b.s_m > a.s_m ? (s - a.s_m) / (b.s_m - a.s_m) : 0.0;
  // v^2 is linear in s under a constant acceleration: exact between far-apart points too.
  const double v2 =
      a.speed_mps * a.speed_mps + f * (b.speed_mps * b.speed_mps - a.speed_mps * a.speed_mps);
  return std::sqrt(std::max(0.0, v2));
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
  if (stopping_) {
    // Braking into the goal; at rest, the goal test on where the robot really stopped:
    // within goal_tolerance_m it is reached, else (the wheels gave less than asked, the
    // pose ran ahead while moving) on towards the goal from here.
    stopped_s_ = left_ == 0.0 && right_ == 0.0 ? stopped_s_ + dt_s : 0.0;
    if (stopped_s_ < kSettleS) return decelerate(dt_s);
    stopping_ = false;
    stopped_s_ = 0.0;
    if ((points_.back() - p).norm() <= options_.goal_tolerance_m) {
      reached_ = true;
      return decelerate(dt_s);
    }
    ++goal_retries_;
  }
  Command c;
  c.active = true;

  // (1) Progress: project onto the path, searching forward from the last segment over
  //     a window of a metre (a path that comes back near itself is not skipped ahead),
  //     and in track mode not past the next corner before the turn there: a way back
  //     from a waypoint runs within millimetres of the way to it, and the robot's
  //     projection jumped onto it short of the waypoint.
  double best = std::numeric_limits<double>::infinity();
  const double window_end = progress_m_ + 1.0;
  const double corner_s = next_corner_ < profile_.size() ? profile_[next_corner_].s_m
                                                         : std::numeric_limits<double>::infinity();
  if (const auto foot =
          nearest(p, index_, -std::numeric_limits<double>::infinity(), window_end, corner_s)) {
    best = foot->distance_m;
    index_ = foot->segment;
    progress_m_ = std::max(progress_m_, foot->s_m);
  }
  if (points_.size() == 1) best = (p - points_[0]).norm();
  if (options_.mode == ControllerMode::kTrack && points_.size() >= 2 &&
      (pointAt(progress_m_) - p).norm() > kRejoinM) {
    rejoin(p, &best);
  }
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
    stopping_ = true;
    stopped_s_ = 0.0;
    return decelerate(dt_s);
  }

  return options_.mode == ControllerMode::kTrack ? stepTrack(pose, dt_s, c)
                                                 : stepPaper(pose, dt_s, c);
}

std::optional<Controller::Foot> Controller::nearest(const Eigen::Vector2d& p, size_t first,
                                                    double from_s, double to_s,
                                                    double before_s) const {
  std::optional<Foot> best;
  for (size_t i = first; i + 1 < points_.size() && s_[i] <= to_s && s_[i] < before_s - 1e-9; ++i) {
    if (s_[i + 1] < from_s) continue;
    const Eigen::Vector2d ab = points_[i + 1] - points_[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - points_[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (points_[i] + t * ab - p).norm();
    if (!best || d < best->distance_m) best = Foot{i, s_[i] + t * std::sqrt(len2), d};
  }
  return best;
}

bool Controller::rejoin(const Eigen::Vector2d& p, double* distance_m) {
  const double corner_s = next_corner_ < profile_.size() ? profile_[next_corner_].s_m
                                                         : std::numeric_limits<double>::infinity();
  const auto foot = nearest(p, 0, progress_m_ - 1.0, progress_m_ + 1.0, corner_s);
  if (!foot) return false;
  const double s = std::min(foot->s_m, corner_s);
  if (std::abs(s - progress_m_) <= kCornerArriveM) return false;
  *distance_m = foot->distance_m;
  index_ = foot->segment;
  progress_m_ = s;
  // Back before corners already turned at: those are ahead again.
  while (passed_corner_ < profile_.size() &&
         progress_m_ < profile_[passed_corner_].s_m - kCornerArriveM) {
    next_corner_ = passed_corner_;
    size_t k = passed_corner_;
    passed_corner_ = std::numeric_limits<size_t>::max();
    while (k > 0) {
      --k;
      if (profile_[k].turn_rad != 0.0) {
        passed_corner_ = k;
        break;
      }
    }
  }
  // A turn on the spot under way was for where the robot is not: dropped (a spin still in
  // the wheels is finished to the plan's direction here, step (4)).
  turning_ = false;
  settling_ = false;
  ++rejoins_;
  return true;
}

Command Controller::command(double left, double right, double dt_s, Command c) {
  const double max_step = options_.max_wheel_accel_mps2 * dt_s;
  left_ = limitStep(left, left_, max_step);
  right_ = limitStep(right, right_, max_step);
  c.left_mps = left_;
  c.right_mps = right_;
  return c;
}

Command Controller::stepPaper(const Pose2& pose, double dt_s, Command c) {
  const Eigen::Vector2d p(pose.x_m, pose.y_m);
  // (3) theta_E: heading to the look-ahead point, in the paper's sign. Within the last
  //     look-ahead distance the point runs on along the final direction, past the goal,
  //     so the robot lines up with the last segment instead of circling the goal point.
  const Eigen::Vector2d target = pointAt(progress_m_ + options_.lookahead_m);
  const Eigen::Vector2d to_target = target - p;
  const double desired = std::atan2(to_target.y(), to_target.x());
  c.theta_e_deg = paperHeadingError(desired - pose.yaw_rad);

  // (4) The table, scaled so that its largest value is the maximum wheel speed; (5) the
  //     acceleration limit per wheel.
  const WheelFractions f = table_.lookup(c.theta_e_deg, c.d_g_m);
  const double scale = options_.max_wheel_speed_mps / table_.maxValue();
  return command(f.left * scale, f.right * scale, dt_s, c);
}

std::optional<Command> Controller::turnStep(const Pose2& pose, double dt_s, Command c) {
  const double b = options_.wheel_base_m;
  const double e = wrapPi(turn_target_rad_ - pose.yaw_rad);
  c.theta_e_deg = paperHeadingError(e);
  // On target: the wheels to rest before driving on (or the turn's last spin stays in the
  // wheels as a curve); once on target the turn ends when they are, whatever the wheels'
  // lag adds (the corrections take the rest; turning back for it would hunt).
  if (std::abs(e) <= options_.turn_tolerance_rad) settling_ = true;
  if (settling_ && (left_ != 0.0 || right_ != 0.0)) return command(0.0, 0.0, dt_s, c);
  if (settling_) {
    settling_ = false;
    turning_ = false;
    return std::nullopt;
  }
  // At rest first: a turn that drives is no turn.
  if (std::abs(0.5 * (left_ + right_)) > 1e-9) return command(0.0, 0.0, dt_s, c);
  // Bang-bang on the angle left: the wheels at -+w, w from the braking curve.
  const double w_max = 2.0 * options_.max_wheel_speed_mps * options_.profile_margin / b;
  const double alpha = 2.0 * options_.max_wheel_accel_mps2 * kTurnBrakeShare / b;
  const double w = std::copysign(std::min(w_max, std::sqrt(2.0 * alpha * std::abs(e))), e);
  return command(-w * b / 2.0, w * b / 2.0, dt_s, c);
}

Command Controller::drive(double v, double curvature, double dt_s, Command c) {
  const double b = options_.wheel_base_m;
  double left = v * (1.0 - curvature * b / 2.0), right = v * (1.0 + curvature * b / 2.0);
  // Keep the curvature, lower the speed, when a wheel would run too fast.
  const double fastest = std::max(std::abs(left), std::abs(right));
  if (fastest > options_.max_wheel_speed_mps) {
    const double scale = options_.max_wheel_speed_mps / fastest;
    left *= scale;
    right *= scale;
  }
  return command(left, right, dt_s, c);
}

double Controller::correction(const Pose2& pose, const Eigen::Vector2d& target, Command* c) const {
  const Eigen::Vector2d to_target = target - Eigen::Vector2d(pose.x_m, pose.y_m);
  c->theta_e_deg = paperHeadingError(std::atan2(to_target.y(), to_target.x()) - pose.yaw_rad);
  const WheelFractions f = table_.lookup(c->theta_e_deg, kFarM);
  const double sum = f.left + f.right;
  return sum > 1e-9 ? 2.0 * (f.right - f.left) / (options_.wheel_base_m * sum) : 0.0;
}

Command Controller::stepTrack(const Pose2& pose, double dt_s, Command c) {
  const Eigen::Vector2d p(pose.x_m, pose.y_m);
  const double v_now = 0.5 * (left_ + right_);
  const bool at_rest = std::abs(v_now) <= kCreepMps + 1e-9;
  const bool spinning = std::abs(right_ - left_) > 2.0 * kCreepMps;
  if (turning_) {
    if (auto turn = turnStep(pose, dt_s, c)) return *turn;
    if (next_corner_ < profile_.size() &&
        profile_[next_corner_].s_m - progress_m_ <= kCornerArriveM) {
      // Turned at the corner: on from it, along the new direction.
      progress_m_ = std::max(progress_m_, profile_[next_corner_].s_m);
      passed_corner_ = next_corner_;
      ++next_corner_;
      while (next_corner_ < profile_.size() && profile_[next_corner_].turn_rad == 0.0) {
        ++next_corner_;
      }
    }
  }

  // (3) At the end of the plan but not at the goal (a one-point plan, or the goal passed
  //     more than goal_tolerance_m to the side): straight to the goal point, facing it
  //     first.
  if (points_.size() < 2 || profile_.empty() || progress_m_ >= s_.back() - kCornerArriveM) {
    const Eigen::Vector2d to_goal = points_.back() - p;
    const double bearing = std::atan2(to_goal.y(), to_goal.x());
    if (at_rest && std::abs(wrapPi(bearing - pose.yaw_rad)) > options_.corner_rad) {
      turn_target_rad_ = bearing;
      turning_ = true;
      settling_ = false;
      if (auto turn = turnStep(pose, dt_s, c)) return *turn;
    }
    const double v =
        std::max(std::min(options_.max_wheel_speed_mps,
                          std::sqrt(2.0 * options_.max_wheel_accel_mps2 * kStopBrakeShare *
                                    std::max(0.0, to_goal.norm() - options_.stop_distance_m / 2))),
                 kCreepMps);
    return drive(v, correction(pose, points_.back(), &c), dt_s, c);
  }

  // The plan's direction just ahead of the robot's progress (after a corner: the new one).
  size_t i = std::min(index_, points_.size() - 2);
  while (i + 2 < points_.size() && s_[i + 1] <= progress_m_ + 1e-6) ++i;
  const Eigen::Vector2d ab = points_[i + 1] - points_[i];
  const Eigen::Vector2d tangent =
      ab.norm() > 0.0 ? Eigen::Vector2d(ab.normalized())
                      : Eigen::Vector2d(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));

  // (4) Corners: arrived (stopped within kCornerArriveM of it), turn on the spot to the
  //     direction after it; and at rest off the plan's direction (the start, after a
  //     replan) the same turn first.
  if (next_corner_ < profile_.size() &&
      profile_[next_corner_].s_m - progress_m_ <= kCornerArriveM && at_rest) {
    // The direction of the plan just after the corner (the robot may have stopped on
    // either side of it).
    const double s_after = profile_[next_corner_].s_m + 1e-6;
    size_t k = 0;
    while (k + 2 < points_.size() && s_[k + 1] <= s_after) ++k;
    const Eigen::Vector2d out = points_[k + 1] - points_[k];
    turn_target_rad_ = std::atan2(out.y(), out.x());
    turning_ = true;
    settling_ = false;
  } else if (const double off =
                 std::abs(wrapPi(std::atan2(tangent.y(), tangent.x()) - pose.yaw_rad));
             at_rest && (off > options_.corner_rad || spinning)) {
    // (A turn that a new plan cut short, the wheels still spinning, is finished to the
    // new plan's direction: driven off, the spin would run on into the drive.)
    turn_target_rad_ = std::atan2(tangent.y(), tangent.x());
    turning_ = true;
    settling_ = false;
  } else if (!turning_ && (off > kBrakeToTurnRad ||
                           (off > options_.corner_rad && std::abs(v_now) <= kSlowMps))) {
    return command(0.0, 0.0, dt_s, c);  // braking at the limit; at rest, the turn above
  }
  if (turning_) {
    if (auto turn = turnStep(pose, dt_s, c)) return *turn;
  }

  // (5) Speed: the profile's at the robot's progress, at least the creep speed while a
  //     stop is ahead. Near a stop the braking curve itself, not the profile's line
  //     between its points 2 cm apart (which would creep up to the stop).
  const double stop_s =
      next_corner_ < profile_.size() ? profile_[next_corner_].s_m : profile_.back().s_m;
  const double braking = std::sqrt(2.0 * options_.max_wheel_accel_mps2 * kStopBrakeShare *
                                   std::max(0.0, stop_s - progress_m_ - kCornerArriveM / 2));
  //     Past a corner turned at, its stop no longer holds: up to the profile's next point
  //     its speed is that point's (a pose moved back along the way in by the localizer
  //     during the turn kept the progress at the corner, and the robot crept at 2 cm/s
  //     until it moved; the acceleration limit, in time, still ramps the speed up).
  double profile_v = profileSpeed(progress_m_);
  if (passed_corner_ < profile_.size() && passed_corner_ + 1 < profile_.size() &&
      progress_m_ < profile_[passed_corner_ + 1].s_m) {
    profile_v = std::max(profile_v, profile_[passed_corner_ + 1].speed_mps);
  }
  const double v = std::max(std::min(profile_v, braking), kCreepMps);
  // (6) Steering: the plan's curvature, a little ahead (the wheels need time, at the
  //     acceleration limit, to take a new curvature: they start on it half that time
  //     early), plus the fuzzy controller's turn for theta_E to a point on the tangent
  //     ahead of the robot's projection.
  //     The target lies as much further ahead as the robot is off the plan: back onto it
  //     at under 45 deg. At lookahead_m alone, 35 mm off after Fig. 7's pose jump (the
  //     robot drove 0.38 s on the old pose, 10 deg off) the robot turned back at 23 deg
  //     and overshot by 17 mm (the wheels take time to change the curvature); on the plan
  //     (millimetres off) the target is where it was.
  const double k_fb = correction(
      pose, pointAt(progress_m_) + tangent * (options_.lookahead_m + c.cross_track_m), &c);
  const auto at =
      std::upper_bound(profile_.begin(), profile_.end(), progress_m_ + v * kCurvaturePreviewS,
                       [](double s, const auto& pt) { return s < pt.s_m; });
  const double k_ff =
      at == profile_.begin() ? profile_.front().curvature_radpm : (at - 1)->curvature_radpm;
  return drive(v, k_ff + k_fb, dt_s, c);
}

}  // namespace nav_fuzzy
