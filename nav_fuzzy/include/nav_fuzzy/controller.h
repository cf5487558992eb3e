// Steering along the plan with the fuzzy controller (paper Fig. 5): heading error theta_E
// to a look-ahead point on the path and the path length D_G left to the goal go into the
// look-up table; out come the two wheel speeds.
//
// Frames and signs: poses are in the map frame with REP 103 yaw (counter-clockwise
// positive). The paper counts angles positive to the right; the conversion happens once,
// in paperHeadingError().
#pragma once

#include <Eigen/Core>

#include <stdexcept>
#include <vector>

#include <nav_world/common.h>

#include "nav_fuzzy/lookup_table.h"

namespace nav_fuzzy {

using nav_world::ConfigError;  ///< thrown by validate(), naming the field

struct ControllerOptions {
  double max_wheel_speed_mps = 0.0;   ///< at the rim, > 0: the world's robot section
  double max_wheel_accel_mps2 = 0.0;  ///< per wheel, > 0: the world's robot section
  double lookahead_m = 0.15;          ///< distance along the path to the steering target
  double goal_tolerance_m = 0.02;     ///< the goal counts as reached within this
  double stop_distance_m = 0.002;     ///< brake to arrive this close to the goal
  /// Throws ConfigError naming the field.
  void validate() const;
};

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< REP 103
};

struct Command {
  double left_mps = 0.0;  ///< at the rim, forward positive
  double right_mps = 0.0;
  bool goal_reached = false;
  bool active = false;         ///< following a path (false: no path, or reached)
  double theta_e_deg = 0.0;    ///< paper sign: positive = turn right
  double d_g_m = 0.0;          ///< path length left
  double cross_track_m = 0.0;  ///< distance from the path
};

/// ROS heading error (target yaw minus robot yaw, counter-clockwise positive, rad) in the
/// paper's convention (positive = turn right, deg). The one place the sign flips.
double paperHeadingError(double ros_error_rad);

class Controller {
 public:
  Controller(LookupTable table, ControllerOptions options);

  /// A new path (points in order, at most a few cm apart). Empty: stop.
  void setPath(const std::vector<Eigen::Vector2d>& points);
  bool hasPath() const { return !points_.empty(); }

  /// One control step at `pose`, dt_s after the previous one: the wheel speeds from the
  /// table, scaled to the maximum wheel speed, then limited to max_wheel_accel_mps2. At
  /// the goal (goal_reached) the wheels ramp down to zero within the same limit.
  Command step(const Pose2& pose, double dt_s);

  /// Zero command now (stale or bad input: stop rather than guess).
  Command stop();

  const LookupTable& table() const { return table_; }
  const ControllerOptions& options() const { return options_; }
  double progress() const { return progress_m_; }

 private:
  /// The point at arc length s (beyond the end: on along the last segment's direction).
  Eigen::Vector2d pointAt(double s) const;
  /// At the goal: ramp both wheels down to zero within the acceleration limit.
  Command decelerate(double dt_s);

  LookupTable table_;
  ControllerOptions options_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> s_;  ///< arc length at each point
  size_t index_ = 0;       ///< segment the robot was last projected onto
  double progress_m_ = 0.0;
  bool reached_ = false;
  double left_ = 0.0, right_ = 0.0;  ///< last command (rate limiter state)
};

}  // namespace nav_fuzzy
