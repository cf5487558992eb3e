// When a scenario run is over, and why: the rules of scenario_monitor, ROS-free.
//
// A run ends
//   - reached:       the robot stood still (settle_s) within goal_tolerance_m of the goal,
//                    every waypoint of the route passed before, in order: come within
//                    waypoint_radius_m of it, or driven past it along a plan that goes
//                    through it (a controller swinging wide at a corner still passed it; a
//                    plan that leaves a waypoint out does not pass it);
//   - no plan:       the planner's latest /plan has been empty (no path) for
//                    no_plan_timeout_s;
//   - stopped short: the robot has stood still for stall_timeout_s with a plan in force,
//                    not at the goal (a controller that gave up, stale poses, a stuck base);
//   - time limit:    timeout_s of sim time passed; the reason says what was left.
// Times are sim seconds, positions metres in the map frame.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace nav_sim {

struct JudgeOptions {
  double timeout_s = 120.0;
  double goal_tolerance_m = 0.02;
  double waypoint_radius_m = 0.3;  ///< a waypoint counts as passed within this distance
  double stop_speed_mps = 1e-3;    ///< slower than this is standing still
  double settle_s = 0.2;           ///< standing at the goal this long is "reached"
  double no_plan_timeout_s = 5.0;
  double stall_timeout_s = 20.0;
  void validate() const;  ///< throws std::invalid_argument naming the option
};

struct Verdict {
  bool reached = false;
  double t_s = 0.0;    ///< reached: when the robot stopped at the goal; else the end
  std::string reason;  ///< "reached", "time limit: ...", "no plan: ...", "stopped short: ..."
};

class ScenarioJudge {
 public:
  /// route: the world's route (last point the goal), visited in order.
  ScenarioJudge(std::vector<Eigen::Vector2d> route, const JudgeOptions& options);

  /// A /plan at sim time t (points <= 2 cm apart; empty: the planner has no path).
  void onPlan(double t_s, const std::vector<Eigen::Vector2d>& points);
  /// The true pose at sim time t and the true forward speed; the verdict once the run
  /// is over (and then always the same one).
  std::optional<Verdict> onTruth(double t_s, const Eigen::Vector2d& position, double speed_mps);

  /// Length left: along the plan in force from the robot's progress on it (searched a
  /// metre ahead, so that laps are counted one by one), else straight through the
  /// waypoints not yet passed. Metres.
  double distanceToGo() const;
  /// Waypoints passed so far (route order).
  size_t waypointsPassed() const { return next_waypoint_; }

 private:
  std::optional<Verdict> end(bool reached, double t_s, std::string reason);
  void advanceOnPlan(const Eigen::Vector2d& p);
  void locateWaypointsOnPlan();
  /// ", waypoint k of n (x, y) never passed", or "" when only the goal is left.
  std::string waypointLeft() const;

  std::vector<Eigen::Vector2d> route_;
  JudgeOptions options_;
  size_t next_waypoint_ = 0;
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  bool have_position_ = false;
  // The plan in force: polyline and cumulative arc length; progress on it.
  std::vector<Eigen::Vector2d> plan_;
  std::vector<double> plan_s_;
  /// Arc length on the plan in force at which it goes through each route point from
  /// next_waypoint_ on, in order (< 0: the plan does not pass through it).
  std::vector<double> waypoint_s_;
  size_t plan_first_waypoint_ = 0;  ///< the route point waypoint_s_[0] is of
  size_t plan_index_ = 0;
  double plan_progress_m_ = 0.0;
  bool had_plan_ = false;
  double no_plan_since_s_ = -1.0;  ///< < 0: a plan is in force (or none was ever sent)
  double still_since_s_ = -1.0;    ///< < 0: moving
  double at_goal_since_s_ = -1.0;  ///< < 0: not standing at the goal
  std::optional<Verdict> verdict_;
};

}  // namespace nav_sim
