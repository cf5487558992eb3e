// Incremental replanning (paper section III.A, last paragraph): the robot follows a plan;
// when a newly sensed obstacle blocks what is left of it, plan again from where the
// robot is now; an obstacle that does not block it leaves the plan as it is.
#pragma once

#include <Eigen/Core>

#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "nav_tangent/planner.h"

namespace nav_tangent {

/// The robot's motion from its poses alone (ROS-free): the speed along its heading over
/// the last kWindowS (one pose to the next is 5 mm at full speed: a NAV200 correction of a
/// millimetre would swing it by 20 %), and jumps: a displacement of more than kJumpM
/// faster than 1.5 x the wheels' top speed, in any direction (a recovery, a kidnap, a 2D
/// Pose Estimate), after which it measures afresh.
class MotionTracker {
 public:
  static constexpr double kWindowS = 0.1;
  static constexpr double kJumpM = 0.1;
  explicit MotionTracker(double max_speed_mps) : max_speed_mps_(max_speed_mps) {}

  struct Motion {
    double speed_mps = 0.0;  ///< along the heading, forward positive; 0 after a jump
    bool jumped = false;
  };
  /// A pose at t_s (a stamp going back starts afresh).
  Motion update(double t_s, const Eigen::Vector2d& position, double heading_rad);

 private:
  double max_speed_mps_;
  std::deque<std::pair<double, Eigen::Vector2d>> recent_;
};

class Replanner {
 public:
  /// How far ahead of the progress so far the robot's position is looked for on the
  /// plan, m. Poses come at the odometry rate (100 Hz, under 1 cm apart at full speed);
  /// a metre also takes a localization correction of several decimetres.
  static constexpr double kProgressWindowM = 1.0;

  explicit Replanner(const PlannerOptions& options) : planner_(options) {}

  /// A new goal (route; the last point is the goal) from the robot's position.
  const PlanResult& setRoute(const Eigen::Vector2d& robot,
                             const std::vector<Eigen::Vector2d>& route);

  /// The robot moved: progress along the plan is tracked (monotonically). With its
  /// heading (rad) and its speed along it (m/s, forward positive), a replan while it moves
  /// starts with a lead-in (see setBrakingDeceleration).
  void updateRobot(const Eigen::Vector2d& robot, double heading_rad = 0.0, double speed_mps = 0.0);

  /// Heading-continuous replanning: a plan made while the robot moves forward at v starts
  /// with a straight lead-in along its heading, as long as the robot needs to brake to a
  /// stop at this deceleration (v^2 / 2a, plus kLeadInExtraM), and the new plan goes on
  /// from the end of it. The robot then never meets a plan that turns away under it: it
  /// rounds or stops and turns at the lead-in's end, on the plan. Without a lead-in (0,
  /// the default; standing still; a lead-in that would leave the room or touch a
  /// collision circle) the plan starts where the robot is.
  void setBrakingDeceleration(double decel_mps2) { braking_decel_mps2_ = decel_mps2; }
  static constexpr double kLeadInExtraM = 0.02;
  /// Slower than this is standing still: no lead-in, m/s.
  static constexpr double kMovingMps = 0.05;
  /// A replan from inside an obstacle's clearance margin (obstaclesAround): the
  /// robot this far outside the circle planned round, m.
  static constexpr double kMarginAtRobotM = 0.001;
  /// ... and that plan is kept (setObstacles) while it keeps this far inside the robot's
  /// distance from the obstacle, m: tracking error, the estimate settling.
  static constexpr double kKeepSlackM = 0.01;

  /// The obstacle set changed (raw circles). Replans from the robot's position when the
  /// rest of the current plan now comes closer to an obstacle than r_R plus half the
  /// clearance margin (plans keep the whole margin); returns true if it did.
  bool setObstacles(const std::vector<Circle>& obstacles);

  bool hasPlan() const { return has_route_ && result_.ok(); }
  const PlanResult& result() const { return result_; }
  /// Length of the current plan's lead-in (0: it starts where the robot was), m.
  double leadIn() const { return lead_in_m_; }
  /// Arc length reached along the current plan.
  double progress() const { return progress_m_; }
  /// Route points not yet reached (the last is the goal).
  std::vector<Eigen::Vector2d> remainingRoute() const;
  const std::vector<Circle>& obstacles() const { return obstacles_; }
  const Planner& planner() const { return planner_; }
  int replans() const { return replans_; }

 private:
  void replan();
  /// The obstacles to plan round from `start`: each whose collision circle plus the
  /// clearance margin has `start` inside it, by less than the margin, made smaller so
  /// that `start` is kMarginAtRobotM outside (never smaller than r_B + r_R). A robot is there when
  /// it drives round an obstacle whose estimate grew (1-2 cm as more of it is seen), or that it
  /// tracks a few millimetres inside. The planner would take such a start out of the circle
  /// straight away from its centre, 90 deg off the robot's heading, and the robot would stop and
  /// turn on the spot; round the smaller circle the plan goes on along it, keeping the
  /// clearance that the robot has. Replans one after the other while the robot rounds
  /// the same obstacle (blockers found in turn) each keep only the robot's distance then,
  /// so the clearance can wear down towards r_B + r_R, never into it.
  std::vector<Circle> obstaclesAround(const Eigen::Vector2d& start) const;
  /// The lead-in's end for the robot's motion now, when it is drivable among `obstacles`.
  std::optional<Eigen::Vector2d> leadInEnd(const std::vector<Circle>& obstacles) const;

  Planner planner_;
  std::vector<Circle> obstacles_;
  std::vector<Eigen::Vector2d> route_;
  size_t next_waypoint_ = 0;
  Eigen::Vector2d robot_ = Eigen::Vector2d::Zero();
  double heading_rad_ = 0.0;
  double speed_mps_ = 0.0;
  double braking_decel_mps2_ = 0.0;
  double lead_in_m_ = 0.0;
  PlanResult result_;
  bool has_route_ = false;
  double progress_m_ = 0.0;
  int replans_ = 0;
};

}  // namespace nav_tangent
