// The Tangent planner (paper section III.A): shortest routes around circular obstacles.
//
// Obstacles come in as raw circles (centre, r_B) in the map frame; the planner inflates
// each by robot_radius_m + clearance_margin_m (paper eq. 9: the collision circle r_B + r_R).
//
// Two methods:
//  - kExact (default): the globally shortest path, found by A* on the tangent graph
//    (bitangent segments between the collision circles plus the arcs on them). Overlapping
//    circles are handled: an arc that runs inside another circle is blocked.
//  - kPaper: the paper's method as printed: go straight when the segment to the goal
//    clears every circle (eq. 8: d > r_B + r_R), else turn at the shorter of the two
//    corners c1, c2 where the tangents from R (eq. 10) and from G (eq. 11) meet, around
//    the first blocking obstacle, and repeat from that corner. Greedy, not shortest.
#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nav_world/common.h>

#include "nav_tangent/geometry.h"
#include "nav_tangent/path.h"

namespace nav_tangent {

enum class Method { kExact, kPaper };

/// Why a plan failed (or kOk). Expected failures, not exceptions.
enum class PlanStatus {
  kOk,
  kInvalidInput,     ///< NaN/Inf coordinates, radius <= 0, empty route
  kStartInObstacle,  ///< the start lies inside a collision circle
  kGoalInObstacle,   ///< a waypoint or the goal lies inside a collision circle
  kUnreachable,      ///< no collision-free path exists (the goal is enclosed)
  kNoCorner,         ///< paper method: no admissible corner around a blocking obstacle
  kLeavesRoom,       ///< the path would leave the room (shrunk by the robot radius)
};

/// Stable tag of a status, for log lines and the CLI ("TANGENT_UNREACHABLE", ...).
const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::kOk;
  std::string message;  ///< human-readable reason when not ok
  Path path;
  /// Arc length along `path` at which each route point is reached (last = goal).
  std::vector<double> waypoint_s_m;
  bool ok() const { return status == PlanStatus::kOk; }
};

using nav_world::ConfigError;  ///< thrown by validate(), naming the field

struct PlannerOptions {
  Method method = Method::kExact;
  double robot_radius_m = 0.0;      ///< r_R, > 0: the world's robot section
  double clearance_margin_m = 0.0;  ///< added to every collision circle, >= 0
  double tolerance_m = 1e-9;        ///< geometric tolerance of the clearance tests, > 0
  /// A start at most this deep inside a collision circle (tracking error near a
  /// boundary) is moved radially just outside the boundary (two tolerance_m) before
  /// planning; deeper is an error.
  double start_inside_tolerance_m = 0.0;
  int paper_max_corners = 64;  ///< paper method: give up after this many corners
  /// Room bounds, when given: the path must stay robot_radius_m inside them.
  std::optional<std::array<double, 4>> room_xmin_ymin_xmax_ymax;
  /// Throws ConfigError naming the field.
  void validate() const;
};

/// Collision circles: each raw obstacle inflated by `by_m`.
std::vector<Circle> inflate(const std::vector<Circle>& obstacles, double by_m);

/// Exact shortest path from start to goal among collision circles (already inflated).
PlanResult planExact(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m);

/// The paper's greedy tangent method among collision circles (already inflated).
PlanResult planPaper(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m, int max_corners);

class Planner {
 public:
  explicit Planner(const PlannerOptions& options);  ///< validates the options
  const PlannerOptions& options() const { return options_; }

  /// Plans from `start` through every point of `route` in order (the last is the goal),
  /// leg by leg, around the raw `obstacles`. Never returns a path through a circle.
  PlanResult plan(const Eigen::Vector2d& start, const std::vector<Eigen::Vector2d>& route,
                  const std::vector<Circle>& obstacles) const;

 private:
  PlannerOptions options_;
};

}  // namespace nav_tangent
