#include "nav_tangent/replanner.h"

#include <algorithm>
#include <cmath>

namespace nav_tangent {

MotionTracker::Motion MotionTracker::update(double t_s, const Eigen::Vector2d& position,
                                            double heading_rad) {
  if (!recent_.empty() && t_s <= recent_.back().first) recent_.clear();
  recent_.emplace_back(t_s, position);
  while (recent_.size() > 2 && t_s - recent_[1].first >= kWindowS) recent_.pop_front();
  Motion m;
  const double dt = t_s - recent_.front().first;
  if (dt <= 0.0 || dt >= 1.0) return m;
  const Eigen::Vector2d moved = position - recent_.front().second;
  m.jumped = moved.norm() > kJumpM && moved.norm() / dt > 1.5 * max_speed_mps_;
  if (m.jumped) {
    recent_.clear();
    recent_.emplace_back(t_s, position);
    return m;
  }
  m.speed_mps = moved.dot(Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad))) / dt;
  return m;
}

const PlanResult& Replanner::setRoute(const Eigen::Vector2d& robot,
                                      const std::vector<Eigen::Vector2d>& route) {
  route_ = route;
  next_waypoint_ = 0;
  robot_ = robot;
  has_route_ = true;
  replan();
  return result_;
}

std::vector<Circle> Replanner::obstaclesAround(const Eigen::Vector2d& start) const {
  const auto& o = planner_.options();
  std::vector<Circle> out = obstacles_;
  for (auto& c : out) {
    const double depth =
        c.radius + o.robot_radius_m + o.clearance_margin_m - (start - c.center).norm();
    if (depth <= 0.0 || depth > o.clearance_margin_m) continue;
    // Never below r_B + r_R (within 1 mm of it the planner backs the start out by that
    // millimetre), nor to a circle of almost nothing.
    const double shrink = std::min(depth + kMarginAtRobotM, o.clearance_margin_m);
    if (c.radius - shrink >= kMarginAtRobotM) c.radius -= shrink;
  }
  return out;
}

void Replanner::replan() {
  const std::vector<Eigen::Vector2d> rest(route_.begin() + static_cast<long>(next_waypoint_),
                                          route_.end());
  progress_m_ = 0.0;
  lead_in_m_ = 0.0;
  const std::vector<Circle> around_robot = obstaclesAround(robot_);
  if (const auto lead = leadInEnd(around_robot)) {
    // From the lead-in's end (further out of a margin the robot is in, when it drives
    // round the obstacle): the margin as far as it is there.
    PlanResult from_lead = planner_.plan(*lead, rest, obstaclesAround(*lead));
    if (from_lead.ok()) {
      Path path;
      path.segments.push_back(Segment::line(robot_, *lead));
      path.append(from_lead.path);
      from_lead.path = std::move(path);
      lead_in_m_ = (*lead - robot_).norm();
      for (double& s : from_lead.waypoint_s_m) s += lead_in_m_;
      result_ = std::move(from_lead);
      return;
    }
  }
  result_ = planner_.plan(robot_, rest, around_robot);
}

std::optional<Eigen::Vector2d> Replanner::leadInEnd(const std::vector<Circle>& obstacles) const {
  if (braking_decel_mps2_ <= 0.0 || speed_mps_ < kMovingMps) return std::nullopt;
  const double length = speed_mps_ * speed_mps_ / (2.0 * braking_decel_mps2_) + kLeadInExtraM;
  const Eigen::Vector2d end =
      robot_ + length * Eigen::Vector2d(std::cos(heading_rad_), std::sin(heading_rad_));
  const auto& o = planner_.options();
  if (o.room_xmin_ymin_xmax_ymax) {  // a convex room: both ends inside keeps the line inside
    const auto& b = *o.room_xmin_ymin_xmax_ymax;
    const double r = o.robot_radius_m;
    if (end.x() < b[0] + r || end.y() < b[1] + r || end.x() > b[2] - r || end.y() > b[3] - r) {
      return std::nullopt;
    }
  }
  Path lead;
  lead.segments.push_back(Segment::line(robot_, end));
  // The whole margin, as every plan keeps it.
  if (lead.clearance(inflate(obstacles, o.robot_radius_m + o.clearance_margin_m)) <
      -o.tolerance_m) {
    return std::nullopt;
  }
  return end;
}

void Replanner::updateRobot(const Eigen::Vector2d& robot, double heading_rad, double speed_mps) {
  robot_ = robot;
  heading_rad_ = heading_rad;
  speed_mps_ = speed_mps;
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
    // From an obstacle the robot is nearer than that (a plan made from inside the
    // margin, obstaclesAround; an estimate that grew under the robot driving round it),
    // the plan is kept while it keeps the robot's present distance less kKeepSlackM, and
    // never comes inside r_B + r_R: a replan would keep the robot's distance less 1 mm,
    // and replanning at each update for the difference would only churn.
    auto circles = inflate(obstacles_, o.robot_radius_m + 0.5 * o.clearance_margin_m);
    for (size_t i = 0; i < circles.size(); ++i) {
      const double contact = obstacles_[i].radius + o.robot_radius_m;
      const double at_robot = (robot_ - circles[i].center).norm() - kKeepSlackM;
      circles[i].radius = std::min(circles[i].radius, std::max(contact, at_robot));
    }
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
