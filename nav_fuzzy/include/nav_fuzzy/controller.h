// Driving the plan. Two modes:
//
// track (the default): a speed profile along the plan from the robot's limits
// (nav_tangent::speedProfile: full speed on lines, the wheel-limited speed on arcs,
// braking ahead of arcs, corners and the goal), the plan's curvature fed forward to both
// wheels, and the paper's fuzzy controller in the loop for the corrections: theta_E to
// a point on the plan's tangent lookahead_m ahead (zero when on the plan and along it,
// on arcs too), the turn the table gives for it added to the plan's curvature. Where the
// plan's heading jumps by more than corner_rad the robot stops and turns on the spot.
//
// paper: the paper's controller alone (Fig. 5): heading error theta_E to a look-ahead
// point on the path and the path length D_G left to the goal go into the look-up table;
// out come the two wheel speeds.
//
// Frames and signs: poses are in the map frame with REP 103 yaw (counter-clockwise
// positive). The paper counts angles positive to the right; the conversion happens once,
// in paperHeadingError().
#pragma once

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nav_world/common.h>

#include <nav_tangent/time_limit.h>

#include "nav_fuzzy/lookup_table.h"

namespace nav_fuzzy {

using nav_world::ConfigError;  ///< thrown by validate(), naming the field

enum class ControllerMode { kTrack, kPaper };

/// "track" / "paper"; nullopt for anything else.
std::optional<ControllerMode> modeFromString(const std::string& name);

struct ControllerOptions {
  ControllerMode mode = ControllerMode::kTrack;
  double max_wheel_speed_mps = 0.0;   ///< at the rim, > 0: the world's robot section
  double max_wheel_accel_mps2 = 0.0;  ///< per wheel, > 0: the world's robot section
  double wheel_base_m = 0.0;          ///< > 0 in track mode: the world's robot section
  /// track: a heading change above this at one point of the plan is a corner (stop and
  /// turn on the spot); rad, (0, pi). The plan's points are 2 cm apart: arcs of radius
  /// down to 0.1 m stay arcs.
  double corner_rad = 0.2;
  double turn_tolerance_rad = 0.005;  ///< track: a turn on the spot ends this close
  /// track: the profile's share of the wheels' speed and acceleration (0, 1]; the rest
  /// is the corrections' room.
  double profile_margin = 1.0;
  double lookahead_m = 0.15;       ///< distance along the path to the steering target
  double goal_tolerance_m = 0.02;  ///< the goal counts as reached within this
  double stop_distance_m = 0.002;  ///< brake to arrive this close to the goal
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

  /// A new path (points in order, at most a few cm apart). Empty: stop. Track mode: the
  /// speed profile along it as the braking envelope (speeding up is the per-wheel
  /// acceleration limit's, in time), so a plan taken over while moving does not stop.
  void setPath(const std::vector<Eigen::Vector2d>& points);
  bool hasPath() const { return !points_.empty(); }

  /// One control step at `pose`, dt_s after the previous one: the wheel speeds from the
  /// table, scaled to the maximum wheel speed, then limited to max_wheel_accel_mps2. Near
  /// the goal the wheels ramp down to zero within the same limit; once they have been at
  /// zero for 0.3 s the goal is reached if the pose is within goal_tolerance_m of it, and
  /// otherwise the robot drives on to it (goalRetries() counts those).
  Command step(const Pose2& pose, double dt_s);

  /// Zero command now (stale or bad input: stop rather than guess).
  Command stop();

  const LookupTable& table() const { return table_; }
  const ControllerOptions& options() const { return options_; }
  double progress() const { return progress_m_; }
  /// Stops short of the goal (beyond goal_tolerance_m) driven on from, since construction.
  int goalRetries() const { return goal_retries_; }
  /// track: pose jumps along the plan the progress was moved to (rejoin), since construction.
  int rejoins() const { return rejoins_; }

 private:
  /// The point at arc length s (beyond the end: on along the last segment's direction).
  Eigen::Vector2d pointAt(double s) const;
  /// At the goal: ramp both wheels down to zero within the acceleration limit.
  Command decelerate(double dt_s);
  /// The paper's step after the projection and the goal test.
  Command stepPaper(const Pose2& pose, double dt_s, Command c);
  /// The track step after the projection and the goal test.
  Command stepTrack(const Pose2& pose, double dt_s, Command c);
  /// track: one step of the turn on the spot to turn_target_rad_; nullopt once it has
  /// ended (on target, the wheels at rest).
  std::optional<Command> turnStep(const Pose2& pose, double dt_s, Command c);
  /// track: the wheels for speed v on `curvature` (1/m, + = left), the speed lowered
  /// when a wheel would exceed the maximum, within the acceleration limit.
  Command drive(double v, double curvature, double dt_s, Command c);
  /// track: the fuzzy table's curvature for theta_E to `target` (into c->theta_e_deg).
  double correction(const Pose2& pose, const Eigen::Vector2d& target, Command* c) const;
  /// Both wheels toward (left, right) within the acceleration limit; into `c`.
  Command command(double left, double right, double dt_s, Command c);
  /// The profile's speed at arc length s (linear between its points).
  double profileSpeed(double s) const;
  /// A point of the path: on segment `segment`, at arc length s_m, distance_m from a pose.
  struct Foot {
    size_t segment;
    double s_m;
    double distance_m;
  };
  /// The nearest point to p on the segments from `first` on that end at or after from_s
  /// and start at or before to_s and before before_s; nullopt if there are none.
  std::optional<Foot> nearest(const Eigen::Vector2d& p, size_t first, double from_s, double to_s,
                              double before_s) const;
  /// track: the pose is more than kRejoinM from the plan at the robot's progress (a pose
  /// jump along the plan): the progress set to the nearest point from a metre back up to
  /// the next corner, back before corners turned at if the robot is; false if unchanged.
  bool rejoin(const Eigen::Vector2d& p, double* distance_m);

  LookupTable table_;
  ControllerOptions options_;
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> s_;  ///< arc length at each point
  size_t index_ = 0;       ///< segment the robot was last projected onto
  double progress_m_ = 0.0;
  bool reached_ = false;
  bool stopping_ = false;            ///< braking into the goal; the goal test once at rest
  double stopped_s_ = 0.0;           ///< how long the commands have been zero while stopping
  int goal_retries_ = 0;             ///< stops short of the goal driven on from
  int rejoins_ = 0;                  ///< track: progress moved to a pose off it (rejoin)
  double left_ = 0.0, right_ = 0.0;  ///< last command (rate limiter state)
  // track mode
  std::vector<nav_tangent::ProfilePoint> profile_;
  size_t next_corner_ = 0;  ///< profile index of the next corner not yet turned (size: none)
  size_t passed_corner_ =
      std::numeric_limits<size_t>::max();  ///< last corner turned at (max: none)
  bool turning_ = false;                   ///< turning on the spot at the corner next_corner_
  bool settling_ = false;         ///< the turn is on target: the wheels to rest, then drive
  double turn_target_rad_ = 0.0;  ///< the heading the turn ends at
};

}  // namespace nav_fuzzy
