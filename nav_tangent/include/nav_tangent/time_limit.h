// The minimum time to drive a path (ROS-free): the physical limit a controller is
// measured against. A differential drive with wheel base b, each wheel |v| <= v_max and
// |a| <= a_max, from rest to rest: on a line the centre may run at v_max; on an arc of
// radius R the outer wheel runs (1 + b / 2R) times the centre speed, so the centre's speed
// and acceleration limits are v_max and a_max over that factor; where the heading jumps
// (a corner between two pieces) the robot stops and turns on the spot, its wheels at
// +-v (angular speed 2 v / b) under the same limits. Changes of curvature with a
// continuous heading (line into arc) cost nothing beyond the lower limit.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "nav_tangent/path.h"

namespace nav_tangent {

struct MotionLimits {
  double wheel_base_m = 0.0;          ///< > 0
  double max_wheel_speed_mps = 0.0;   ///< > 0, at the rim
  double max_wheel_accel_mps2 = 0.0;  ///< > 0
  /// Throws nav_world::ConfigError naming the field.
  void validate() const;
};

/// One point of a speed profile along a path's points.
struct ProfilePoint {
  double s_m = 0.0;              ///< arc length along the points
  double speed_mps = 0.0;        ///< the fastest centre speed here (0 at stops)
  double curvature_radpm = 0.0;  ///< signed (+ = left) of the piece from here to the next
  double turn_rad = 0.0;         ///< signed: a corner here, stop and turn on the spot
};

/// The fastest profile along `points` under `limits` that ends at rest, stops at every
/// corner (a heading change above corner_rad at one point) and starts at v_start_mps (0
/// from rest; a plan taken over while moving starts at the current speed, braking at the
/// limit where the path asks for less). Curvature from the circle through each point and
/// its neighbours. Repeated points are dropped; fewer than two points: empty.
/// accelerate false: the braking envelope only (the speed limits and the braking into
/// every stop and arc, no speeding up from a stop: a controller's acceleration limit
/// does that in time, from wherever the robot really is).
std::vector<ProfilePoint> speedProfile(const std::vector<Eigen::Vector2d>& points,
                                       const MotionLimits& limits, double corner_rad = 0.2,
                                       double v_start_mps = 0.0, bool accelerate = true);

/// Time (s) of a turn on the spot through |angle_rad| from rest to rest.
double turnInPlaceTime(double angle_rad, const MotionLimits& limits);

/// Minimum time (s) along `path` from rest to rest. Heading jumps between segments above
/// 1e-6 rad are stops with a turn on the spot. ds_m: the integration step (the error of
/// the profile is of the order of ds / length).
double minimumTime(const Path& path, const MotionLimits& limits, double ds_m = 0.002);

/// The same for a path known only by its points (a nav_msgs/Path as published, 2 cm
/// apart): the curvature at each point from the circle through it and its neighbours; a
/// heading change above corner_rad at one point is a corner (stop and turn). With
/// points 2 cm apart an arc of radius R turns 0.02 / R rad per point, so the default
/// (0.2 rad) takes arcs down to R = 0.1 m as arcs.
/// joins: indices of points where a new plan joins an executed path (a replan): no bend
/// there, the robot steers onto the new plan (its few millimetres off the old one make
/// no corner), unless the heading from the old plan's last piece to the new plan's first
/// changes by more than corner_rad: then a corner, as a replan that came while the robot
/// stood at a waypoint and turned it there.
double minimumTime(const std::vector<Eigen::Vector2d>& points, const MotionLimits& limits,
                   double corner_rad = 0.2, const std::vector<size_t>& joins = {});

}  // namespace nav_tangent
