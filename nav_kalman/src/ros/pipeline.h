// Messages in, messages out: the localizer as the nodelet and `localize_bag` both run it,
// so that a bag replay computes exactly what the live node computed.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_ros_util/ros/params.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_world/common.h>
#include <ros/node_handle.h>
#include <sensor_msgs/JointState.h>

#include <optional>
#include <string>

#include "nav_kalman/localizer.h"

namespace nav_kalman {

struct PipelineOptions {
  LocalizerOptions localizer;
  std::string map_frame = nav_world::frames::kMap;
  std::string odom_frame = nav_world::frames::kOdom;
  std::string left_joint = nav_world::frames::kLeftWheelJoint;
  std::string right_joint = nav_world::frames::kRightWheelJoint;
  double prediction_horizon_s = 0.02;  ///< /pose_predicted: the paper's (k+1), one control step
  /// /nav200/pose: "always" applied (a NAV200 in positioning mode), "fallback" only while
  /// no reflector scan came for fallback_after_s (depends on arrival order: a bag replay
  /// may then start differently from the live run), "never" (reflector scans only).
  std::string nav200_pose_mode = "never";
  double fallback_after_s = 1.0;
  bool publish_tf = true;  ///< the nodelet broadcasts map->odom (localize_bag writes no tf)
};

/// Options for a world file (nav_world): reflectors, robot geometry, NAV200 mount and
/// noise; everything else at its default. Throws nav_world::WorldError / ConfigError.
PipelineOptions optionsFromWorld(const std::string& world_file);

/// The localizer's parameters (config/localizer.yaml): world_file (required) through
/// optionsFromWorld, then every other key, strictly: a missing world_file, an unknown key,
/// a wrong type or a value out of range throws nav_ros_util::ParamError naming the key.
/// The last check is for unknown keys: a caller that reads keys of its own reads (or
/// allows) them before.
PipelineOptions loadOptions(nav_ros_util::ParamLoader& params);

/// The same from the nodelet's private namespace on the parameter server (tag KALMAN_PARAM).
PipelineOptions loadOptions(const ros::NodeHandle& private_nh);

class LocalizerPipeline {
 public:
  struct Output {
    geometry_msgs::PoseWithCovarianceStamped pose;       ///< at the wheel sample's stamp
    geometry_msgs::PoseWithCovarianceStamped predicted;  ///< prediction_horizon_s later
  };

  explicit LocalizerPipeline(PipelineOptions options);

  /// Odometry advances the filter: the estimate at the message's stamp, once initialised.
  std::optional<Output> onJointState(const sensor_msgs::JointState& msg);
  void onScan(const nav_stack_msgs::ReflectorScan& msg);
  void onNav200Pose(const geometry_msgs::PoseWithCovarianceStamped& msg);
  /// rviz "2D Pose Estimate": base_link in map.
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg);

  const Localizer& localizer() const { return localizer_; }
  const PipelineOptions& options() const { return options_; }
  long rejectedMessages() const { return rejected_; }
  const std::string& lastProblem() const { return last_problem_; }

 private:
  void reject(const std::string& text);

  PipelineOptions options_;
  Localizer localizer_;
  double last_scan_s_ = -1e9;
  long rejected_ = 0;
  std::string last_problem_;
};

}  // namespace nav_kalman
