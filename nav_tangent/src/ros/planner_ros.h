// The ROS side of the Tangent planner: subscribes the robot pose, goals, routes and
// obstacles; publishes /plan, /plan_markers and diagnostics. No planning math here: it
// converts and calls nav_tangent::Replanner.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Path.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <nav_ros_util/ros/diagnostics.h>
#include <nav_world/common.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "nav_tangent/replanner.h"

namespace nav_tangent {

struct PlannerRosOptions {
  PlannerOptions planner;
  std::string map_frame = nav_world::frames::kMap;
  double path_spacing_m = 0.02;
  double transform_timeout_s = 0.2;
  std::string world_file;         ///< the robot's radius, the room, the known obstacles, the route
  bool route_from_world = false;  ///< plan the world's route once the first pose arrives
  /// > 0: obstacle detection must be looking. While its newest /obstacles is older than
  /// this (s, against the pose's stamp), or none has come, the plan is withheld (an empty
  /// /plan: the robot stops) and replanned from where the robot is once it reports again.
  /// 0: /obstacles is not watched (an oracle, known obstacles only).
  double obstacles_max_age_s = 0.0;
  /// Heading-continuous replans (Replanner::setBrakingDeceleration): a plan made while the
  /// robot moves starts with the straight lead-in it needs to brake at the world's
  /// max_wheel_accel. false: every plan starts where the robot is.
  bool heading_continuous = true;
  double braking_decel_mps2 = 0.0;      ///< from world_file's robot (max_wheel_accel)
  double max_speed_mps = 0.0;           ///< from world_file's robot (max_wheel_speed)
  std::vector<Circle> known_obstacles;  ///< from world_file (raw)
  std::vector<Eigen::Vector2d> world_route;
};

class PlannerRos {
 public:
  /// Reads parameters from private_nh (throws nav_ros_util::ParamError or
  /// nav_world::WorldError naming the problem), then subscribes and advertises.
  PlannerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

 private:
  static PlannerRosOptions loadOptions(const ros::NodeHandle& private_nh);
  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg);
  void onGoal(const geometry_msgs::PoseStamped& msg);
  void onRoute(const nav_msgs::Path& msg);
  void onObstacles(const nav_stack_msgs::CircleObstacleArray& msg);
  void startRoute(const std::vector<Eigen::Vector2d>& route, const std::string& why);
  std::optional<Eigen::Vector2d> toMap(const geometry_msgs::PoseStamped& msg);
  void publishPlan();           ///< the current plan (empty when there is none, or withheld: stop)
  bool detectionBlind() const;  ///< watched, and no recent /obstacles (needs mutex_)
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  PlannerRosOptions options_;
  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher plan_pub_;
  ros::Publisher marker_pub_;
  std::vector<ros::Subscriber> subs_;
  nav_ros_util::DiagnosticUpdater diagnostics_;
  ros::Timer diagnostics_timer_;

  // Guarded by mutex_: everything below (callbacks may run on several manager threads).
  std::mutex mutex_;
  Replanner replanner_;
  std::optional<Eigen::Vector2d> robot_;
  /// The robot's speed for the replanner's lead-in, and its pose's jumps: a jump farther
  /// than MotionTracker::kJumpM from the plan in force is replanned from.
  MotionTracker motion_;
  ros::Time pose_stamp_;                        ///< of the latest pose
  ros::Time obstacles_stamp_;                   ///< newest reading detection accounted for
  bool withheld_ = false;                       ///< the plan is withheld: detection blind
  std::vector<Eigen::Vector2d> pending_route_;  ///< a goal that came before any pose
  std::vector<Circle> sensed_obstacles_;
  bool world_route_started_ = false;
  double last_plan_ms_ = 0.0;
  int plans_ = 0;
  int rejected_inputs_ = 0;
};

}  // namespace nav_tangent
