// A planned path: straight lines and arcs on the collision circles.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <vector>

#include "nav_tangent/geometry.h"

namespace nav_tangent {

/// One piece of a path. A line runs from start to end. An arc runs on the circle
/// (center, radius) from angle start_rad through sweep_rad (signed, + = counter-clockwise).
struct Segment {
  enum class Type { kLine, kArc };
  Type type = Type::kLine;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  // Arcs only.
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double start_rad = 0.0;
  double sweep_rad = 0.0;

  static Segment line(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  static Segment arc(const Eigen::Vector2d& center, double radius, double start_rad,
                     double sweep_rad);
  double length() const;
  /// The point at arc length s from the segment's start (clamped to [0, length()]).
  Eigen::Vector2d pointAt(double s) const;
};

struct Path {
  std::vector<Segment> segments;
  double length() const;
  bool empty() const { return segments.empty(); }
  Eigen::Vector2d start() const { return segments.front().start; }
  Eigen::Vector2d end() const { return segments.back().end; }
  /// Appends `other` (which should start where this path ends).
  void append(const Path& other);
  /// Points along the path, the first at its start and the last at its end, with
  /// consecutive points at most max_spacing_m apart (along arcs too).
  std::vector<Eigen::Vector2d> sample(double max_spacing_m) const;
  /// Arc length of the point of the path nearest to p, searched in [s_from_m, s_to_m]
  /// (a path that passes the same place twice, a route driven in laps, needs the upper
  /// bound: else rounding picks any lap). Ties go to the smaller arc length.
  double project(const Eigen::Vector2d& p, double s_from_m = 0.0,
                 double s_to_m = std::numeric_limits<double>::infinity()) const;
  /// Smallest clearance of the path, from arc length s_from_m on, to the circles
  /// (distance to the boundary; negative inside). +inf for no circles.
  double clearance(const std::vector<Circle>& circles, double s_from_m = 0.0) const;
  /// The part of the path from arc length s_m to its end.
  Path suffix(double s_m) const;
};

}  // namespace nav_tangent
