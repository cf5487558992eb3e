#include "nav_tangent/planner.h"

#include <cmath>
#include <sstream>

namespace nav_tangent {
namespace {

bool finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::string describe(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

PlanResult failure(PlanStatus status, std::string message) {
  PlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

/// Index of a circle that contains p deeper than tol, or -1.
int containing(const Eigen::Vector2d& p, const std::vector<Circle>& circles, double tol) {
  for (size_t i = 0; i < circles.size(); ++i) {
    if ((p - circles[i].center).norm() < circles[i].radius - tol) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "TANGENT_OK";
    case PlanStatus::kInvalidInput:
      return "TANGENT_INVALID_INPUT";
    case PlanStatus::kStartInObstacle:
      return "TANGENT_START_IN_OBSTACLE";
    case PlanStatus::kGoalInObstacle:
      return "TANGENT_GOAL_IN_OBSTACLE";
    case PlanStatus::kUnreachable:
      return "TANGENT_UNREACHABLE";
    case PlanStatus::kNoCorner:
      return "TANGENT_NO_CORNER";
    case PlanStatus::kLeavesRoom:
      return "TANGENT_LEAVES_ROOM";
  }
  return "TANGENT_UNKNOWN";
}

void PlannerOptions::validate() const {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw ConfigError(std::string("planner option ") + what);
  };
  check(std::isfinite(robot_radius_m) && robot_radius_m > 0.0, "robot_radius_m must be > 0");
  check(std::isfinite(clearance_margin_m) && clearance_margin_m >= 0.0,
        "clearance_margin_m must be >= 0");
  check(std::isfinite(tolerance_m) && tolerance_m > 0.0 && tolerance_m < 1e-3,
        "tolerance_m must be in (0, 1e-3)");
  check(std::isfinite(start_inside_tolerance_m) && start_inside_tolerance_m >= 0.0,
        "start_inside_tolerance_m must be >= 0");
  check(paper_max_corners > 0, "paper_max_corners must be > 0");
  if (room_xmin_ymin_xmax_ymax) {
    const auto& r = *room_xmin_ymin_xmax_ymax;
    check(r[2] - r[0] > 2.0 * robot_radius_m && r[3] - r[1] > 2.0 * robot_radius_m,
          "room must be wider and longer than the robot");
  }
}

std::vector<Circle> inflate(const std::vector<Circle>& obstacles, double by_m) {
  std::vector<Circle> out;
  out.reserve(obstacles.size());
  for (const auto& o : obstacles) out.push_back(Circle{o.center, o.radius + by_m});
  return out;
}

Planner::Planner(const PlannerOptions& options) : options_(options) { options_.validate(); }

PlanResult Planner::plan(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& route,
                         const std::vector<Circle>& obstacles) const {
  const double tol = options_.tolerance_m;
  // (1) Check every input that crosses the boundary.
  if (!finite(start)) return failure(PlanStatus::kInvalidInput, "start is not finite");
  if (route.empty()) return failure(PlanStatus::kInvalidInput, "no goal given");
  for (size_t i = 0; i < route.size(); ++i) {
    if (!finite(route[i])) {
      return failure(PlanStatus::kInvalidInput,
                     "route point " + std::to_string(i) + " is not finite");
    }
  }
  for (size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    if (!finite(o.center) || !std::isfinite(o.radius) || o.radius <= 0.0) {
      return failure(PlanStatus::kInvalidInput,
                     "obstacle " + std::to_string(i) + " needs a finite centre and radius > 0");
    }
  }
  // The same obstacle twice (the map and a sensor both report it) is one obstacle: two
  // identical circles would each count the other's whole boundary as blocked.
  std::vector<Circle> unique;
  for (const auto& o : obstacles) {
    bool seen = false;
    for (const auto& u : unique)
      seen |= (u.center - o.center).norm() < tol && std::abs(u.radius - o.radius) < tol;
    if (!seen) unique.push_back(o);
  }
  const auto circles = inflate(unique, options_.robot_radius_m + options_.clearance_margin_m);

  // (2) A start slightly inside a circle (tracking error) goes onto its boundary.
  Eigen::Vector2d from = start;
  Path lead_in;
  if (int c = containing(from, circles, tol); c >= 0) {
    const Eigen::Vector2d out = from - circles[c].center;
    const double depth = circles[c].radius - out.norm();
    if (depth > options_.start_inside_tolerance_m || out.norm() <= 0.0) {
      return failure(PlanStatus::kStartInObstacle,
                     "start " + describe(start) + " is inside obstacle " + std::to_string(c));
    }
    // Just outside (by two tolerances): exactly on the boundary, rounding put it inside as
    // often as not, and then every tangent from it crossed the circle (a replan 3-4 cm
    // inside one failed with "the goal is enclosed").
    from = circles[c].center + out.normalized() * (circles[c].radius + 2.0 * tol);
    lead_in.segments.push_back(Segment::line(start, from));
    if (containing(from, circles, tol) >= 0) {
      return failure(PlanStatus::kStartInObstacle,
                     "start " + describe(start) + " is inside overlapping obstacles");
    }
  }
  for (size_t i = 0; i < route.size(); ++i) {
    if (int c = containing(route[i], circles, tol); c >= 0) {
      return failure(PlanStatus::kGoalInObstacle,
                     (i + 1 == route.size() ? "goal " : "waypoint " + std::to_string(i) + " ") +
                         describe(route[i]) + " is inside obstacle " + std::to_string(c));
    }
  }

  // (3) Leg by leg.
  PlanResult result;
  result.path = lead_in;
  for (size_t i = 0; i < route.size(); ++i) {
    PlanResult leg = options_.method == Method::kExact
                         ? planExact(from, route[i], circles, tol)
                         : planPaper(from, route[i], circles, tol, options_.paper_max_corners);
    if (!leg.ok()) {
      leg.message = "leg " + std::to_string(i) + " to " + describe(route[i]) + ": " + leg.message;
      return leg;
    }
    result.path.append(leg.path);
    result.waypoint_s_m.push_back(result.path.length());
    from = route[i];
  }

  // (4) The room: every sampled point stays robot_radius_m inside the walls.
  if (options_.room_xmin_ymin_xmax_ymax) {
    const auto& r = *options_.room_xmin_ymin_xmax_ymax;
    const double m = options_.robot_radius_m - tol;
    for (const auto& p : result.path.sample(0.01)) {
      if (p.x() < r[0] + m || p.x() > r[2] - m || p.y() < r[1] + m || p.y() > r[3] - m) {
        return failure(PlanStatus::kLeavesRoom,
                       "the shortest path passes " + describe(p) + ", too close to the walls");
      }
    }
  }
  return result;
}

}  // namespace nav_tangent
