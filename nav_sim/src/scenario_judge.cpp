#include "nav_sim/scenario_judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace nav_sim {
namespace {

/// How far ahead of the progress so far the robot is looked for on the plan (m): a route
/// of laps passes each place once a lap (the planner's Replanner does the same).
constexpr double kProgressWindowM = 1.0;
/// A plan goes through a waypoint when one of its points (<= 2 cm apart) is this close.
constexpr double kOnPlanM = 0.015;

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, pattern, args...);
  return text;
}

}  // namespace

void JudgeOptions::validate() const {
  const auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      throw std::invalid_argument(std::string("JudgeOptions: ") + name + " must be > 0");
  };
  positive(timeout_s, "timeout_s");
  positive(goal_tolerance_m, "goal_tolerance_m");
  positive(waypoint_radius_m, "waypoint_radius_m");
  positive(stop_speed_mps, "stop_speed_mps");
  positive(settle_s, "settle_s");
  positive(no_plan_timeout_s, "no_plan_timeout_s");
  positive(stall_timeout_s, "stall_timeout_s");
}

ScenarioJudge::ScenarioJudge(std::vector<Eigen::Vector2d> route, const JudgeOptions& options)
    : route_(std::move(route)), options_(options) {
  options_.validate();
  if (route_.empty()) throw std::invalid_argument("ScenarioJudge: the route has no goal");
}

void ScenarioJudge::onPlan(double t_s, const std::vector<Eigen::Vector2d>& points) {
  plan_ = points;
  plan_s_.assign(plan_.size(), 0.0);
  for (size_t i = 1; i < plan_.size(); ++i)
    plan_s_[i] = plan_s_[i - 1] + (plan_[i] - plan_[i - 1]).norm();
  plan_index_ = 0;
  plan_progress_m_ = 0.0;
  locateWaypointsOnPlan();
  if (plan_.empty()) {
    if (no_plan_since_s_ < 0.0) no_plan_since_s_ = t_s;
  } else {
    had_plan_ = true;
    no_plan_since_s_ = -1.0;
    if (have_position_) advanceOnPlan(position_);
  }
}

void ScenarioJudge::locateWaypointsOnPlan() {
  waypoint_s_.clear();
  plan_first_waypoint_ = next_waypoint_;
  size_t from = 0;  // the waypoints come in order along the plan
  for (size_t k = next_waypoint_; k < route_.size(); ++k) {
    double s = -1.0;
    for (size_t i = from; i < plan_.size(); ++i) {
      if ((plan_[i] - route_[k]).norm() <= kOnPlanM) {
        s = plan_s_[i];
        from = i + 1;
        break;
      }
    }
    waypoint_s_.push_back(s);
    if (s < 0.0) break;  // the rest can only be passed by coming near them
  }
}

void ScenarioJudge::advanceOnPlan(const Eigen::Vector2d& p) {
  // Nearest point of the polyline, from the segment reached so far up to a window ahead.
  double best = std::numeric_limits<double>::infinity();
  const double window_end = plan_progress_m_ + kProgressWindowM;
  for (size_t i = plan_index_; i + 1 < plan_.size() && plan_s_[i] <= window_end; ++i) {
    const Eigen::Vector2d ab = plan_[i + 1] - plan_[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - plan_[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (plan_[i] + t * ab - p).norm();
    if (d < best) {
      best = d;
      plan_index_ = i;
      plan_progress_m_ = std::max(plan_progress_m_, plan_s_[i] + t * std::sqrt(len2));
    }
  }
}

double ScenarioJudge::distanceToGo() const {
  if (!plan_.empty()) return std::max(0.0, plan_s_.back() - plan_progress_m_);
  double left = 0.0;
  Eigen::Vector2d from = position_;
  for (size_t i = next_waypoint_; i < route_.size(); ++i) {
    left += (route_[i] - from).norm();
    from = route_[i];
  }
  return left;
}

std::string ScenarioJudge::waypointLeft() const {
  if (next_waypoint_ + 1 >= route_.size()) return "";
  const Eigen::Vector2d& w = route_[next_waypoint_];
  return format(", waypoint %zu of %zu (%.2f, %.2f) never passed", next_waypoint_ + 1,
                route_.size(), w.x(), w.y());
}

std::optional<Verdict> ScenarioJudge::end(bool reached, double t_s, std::string reason) {
  verdict_ = Verdict{reached, t_s, std::move(reason)};
  return verdict_;
}

std::optional<Verdict> ScenarioJudge::onTruth(double t_s, const Eigen::Vector2d& p,
                                              double speed_mps) {
  if (verdict_) return verdict_;
  position_ = p;
  have_position_ = true;
  if (!plan_.empty()) advanceOnPlan(p);
  // (1) Waypoints are passed in order; the goal only counts after all of them (a route
  //     may end where it began).
  while (next_waypoint_ + 1 < route_.size()) {
    const bool near = (p - route_[next_waypoint_]).norm() <= options_.waypoint_radius_m;
    const size_t j = next_waypoint_ - plan_first_waypoint_;  // on the plan in force
    const bool driven_past = !plan_.empty() && next_waypoint_ >= plan_first_waypoint_ &&
                             j < waypoint_s_.size() && waypoint_s_[j] >= 0.0 &&
                             plan_progress_m_ >= waypoint_s_[j] - kOnPlanM;
    if (!near && !driven_past) break;
    ++next_waypoint_;
  }
  const double to_goal = (p - route_.back()).norm();
  const bool still = std::abs(speed_mps) < options_.stop_speed_mps;
  // (2) Reached: standing still for settle_s within the tolerance of the goal.
  if (next_waypoint_ + 1 == route_.size() && to_goal <= options_.goal_tolerance_m && still) {
    if (at_goal_since_s_ < 0.0) at_goal_since_s_ = t_s;
    if (t_s - at_goal_since_s_ >= options_.settle_s) return end(true, at_goal_since_s_, "reached");
  } else {
    at_goal_since_s_ = -1.0;
  }
  // (3) No plan for too long.
  if (no_plan_since_s_ >= 0.0 && t_s - no_plan_since_s_ >= options_.no_plan_timeout_s) {
    return end(false, t_s,
               format("no plan: the planner has published no path for %.1f s (see its log)",
                      t_s - no_plan_since_s_));
  }
  // (4) Standing still with a plan in force, not at the goal.
  if (still && had_plan_ && !plan_.empty() && at_goal_since_s_ < 0.0) {
    if (still_since_s_ < 0.0) still_since_s_ = t_s;
    if (t_s - still_since_s_ >= options_.stall_timeout_s) {
      return end(false, t_s,
                 format("stopped short: standing for %.1f s, %.3f m from the goal, %.2f m of the "
                        "plan left",
                        t_s - still_since_s_, to_goal, distanceToGo()) +
                     waypointLeft());
    }
  } else if (!still) {
    still_since_s_ = -1.0;
  }
  // (5) The time limit, saying what was left.
  if (t_s >= options_.timeout_s) {
    return end(false, t_s,
               format("time limit: %.0f s of sim time, %.3f m from the goal", options_.timeout_s,
                      to_goal) +
                   waypointLeft());
  }
  return std::nullopt;
}

}  // namespace nav_sim
