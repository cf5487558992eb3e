// The ROS side of the localizer: subscriptions, /pose, /pose_predicted, the map->odom
// transform and diagnostics around a LocalizerPipeline. No filter math here.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <nav_ros_util/ros/diagnostics.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "pipeline.h"

namespace nav_kalman {

class LocalizerRos {
 public:
  /// Reads the parameters (throws naming a bad one), subscribes and advertises.
  LocalizerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);

 private:
  void onJointState(const sensor_msgs::JointState& msg);
  void onOdom(const nav_msgs::Odometry& msg);
  void publishTransformIfMatched(const ros::Time& stamp);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  /// The reflector map's health (nav_kalman/map_health.h): moved, missing, unmapped.
  void diagnoseMap(diagnostic_updater::DiagnosticStatusWrapper& status);

  ros::NodeHandle nh_;
  ros::Publisher pose_pub_, predicted_pub_;
  std::vector<ros::Subscriber> subs_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  nav_ros_util::DiagnosticUpdater diagnostics_;
  ros::Timer diagnostics_timer_;
  bool publish_tf_ = true;

  // Guarded by mutex_: the pipeline and the stamp-matched buffers (callbacks may run on
  // several manager threads).
  std::mutex mutex_;
  std::unique_ptr<LocalizerPipeline> pipeline_;
  std::map<ros::Time, Eigen::Vector3d> filtered_by_stamp_;  ///< map->base_link per stamp
  std::map<ros::Time, geometry_msgs::Pose> odom_by_stamp_;  ///< odom->base_link per stamp
  ros::Time last_tf_stamp_;
  long logged_recoveries_ = 0;  ///< localizer stats already logged
  long logged_ambiguous_ = 0;
};

}  // namespace nav_kalman
