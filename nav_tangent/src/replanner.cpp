#include "nav_tangent/replanner.h"

namespace nav_tangent {

const PlanResult& Replanner::setRoute(const Eigen::Vector2d& robot,
                                      const std::vector<Eigen::Vector2d>& route) {
  route_ = route;
  next_waypoint_ = 0;
  robot_ = robot;
  has_route_ = true;
  replan();
  return result_;
}

void Replanner::replan() {
  const std::vector<Eigen::Vector2d> rest(route_.begin() + static_cast<long>(next_waypoint_),
                                          route_.end());
  result_ = planner_.plan(robot_, rest, obstacles_);
  progress_m_ = 0.0;
}

void Replanner::updateRobot(const Eigen::Vector2d& robot) {
  robot_ = robot;
  if (!hasPlan()) return;
  // Searched a window ahead only: a route driven in laps passes each place once a lap,
  // and the nearest point over the whole rest of the plan is then on any lap (a 0.3 m
  // pose correction in Fig. 7 once moved the progress to the end of the last one).
  progress_m_ = std::max(progress_m_,
                         result_.path.project(robot, progress_m_, progress_m_ + kProgressWindowM));
  // Waypoints passed (the plan's waypoint_s_m are relative to the remaining route).
  size_t passed = 0;
  while (passed < result_.waypoint_s_m.size() &&
         result_.waypoint_s_m[passed] <= progress_m_ + 1e-9) {
    ++passed;
  }
  // Keep the goal itself in the route.
  const size_t remaining = route_.size() - next_waypoint_;
  if (passed >= remaining) passed = remaining - 1;
  if (passed > 0) {
    next_waypoint_ += passed;
    result_.waypoint_s_m.erase(result_.waypoint_s_m.begin(),
                               result_.waypoint_s_m.begin() + static_cast<long>(passed));
  }
}

bool Replanner::setObstacles(const std::vector<Circle>& obstacles) {
  obstacles_ = obstacles;
  if (!has_route_) return false;
  if (result_.ok()) {
    const auto& o = planner_.options();
    // Plans keep clearance_margin_m; the plan is kept while it keeps half of it. The
    // other half absorbs a sensed obstacle's estimate settling by millimetres from scan
    // to scan, which would otherwise replan at every update of a circle the path hugs.
    const auto circles = inflate(obstacles_, o.robot_radius_m + 0.5 * o.clearance_margin_m);
    if (result_.path.clearance(circles, progress_m_) >= -o.tolerance_m) return false;
  }
  // Blocked (or no plan yet, e.g. the goal was unreachable before): plan again.
  replan();
  ++replans_;
  return true;
}

std::vector<Eigen::Vector2d> Replanner::remainingRoute() const {
  return {route_.begin() + static_cast<long>(next_waypoint_), route_.end()};
}

}  // namespace nav_tangent
