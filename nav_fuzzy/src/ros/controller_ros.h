// The ROS side of the fuzzy controller: /plan, /pose, /pose_predicted in; /wheel_cmd and
// /cmd_vel out at a fixed rate (ROS time, so sim time too); diagnostics. No control math
// here: it converts and calls nav_fuzzy::Controller.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <nav_ros_util/ros/diagnostics.h>
#include <nav_world/common.h>

#include "nav_fuzzy/controller.h"

namespace nav_fuzzy {

struct ControllerRosOptions {
  ControllerOptions controller;
  std::string fll_file;
  std::string world_file;  ///< the robot's wheel base and wheel limits (robot section)
  int table_cells_per_piece = 40;
  double wheel_base_m = 0.0;      ///< from world_file
  double control_rate_hz = 50.0;  ///< timer trigger; also the staleness check rate
  std::string trigger = "pose";   ///< "pose": a step per /pose message; "timer": at control_rate_hz
  double pose_timeout_s = 0.5;    ///< no fresh pose for longer: stop
  double predicted_pose_timeout_s = 0.2;  ///< steer on /pose_predicted while this fresh
  double plan_timeout_s = 0.0;            ///< 0: a plan does not expire
  std::string map_frame = nav_world::frames::kMap;
  std::string base_frame = nav_world::frames::kBaseLink;
};

class ControllerRos {
 public:
  /// Reads and validates the parameters (throws naming the problem), compiles the
  /// look-up table from the FLL, subscribes and starts the control timer.
  ControllerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

 private:
  static ControllerRosOptions loadOptions(const ros::NodeHandle& private_nh);
  void onPlan(const nav_msgs::Path& msg);
  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg, bool predicted);
  void onTimer(const ros::TimerEvent& event);
  /// One control step at `now` (caller holds no lock); publishes the command.
  void control(const ros::Time& now);
  void publish(const Command& command, const ros::Time& stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  ControllerRosOptions options_;
  ros::NodeHandle nh_;
  ros::Publisher wheel_pub_;
  ros::Publisher twist_pub_;
  std::vector<ros::Subscriber> subs_;
  nav_ros_util::DiagnosticUpdater diagnostics_;
  ros::Timer timer_;
  ros::Timer diagnostics_timer_;

  // Guarded by mutex_ (subscriber callbacks and the timer may run on different threads).
  std::mutex mutex_;
  std::unique_ptr<Controller> controller_;
  std::optional<Pose2> pose_, predicted_;
  ros::Time pose_stamp_, predicted_stamp_, plan_stamp_, last_step_;
  Command last_command_;
  std::string state_ = "waiting for a plan";
  int rejected_inputs_ = 0;
  int stale_stops_ = 0;
};

}  // namespace nav_fuzzy
