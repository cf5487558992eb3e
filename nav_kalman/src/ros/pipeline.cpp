#include "pipeline.h"

#include <nav_world/common.h>
#include <nav_world/world.h>

#include <Eigen/Dense>

#include <cmath>

#include "conversions.h"
#include "nav_kalman/world_options.h"

namespace nav_kalman {

PipelineOptions optionsFromWorld(const std::string& world_file) {
  using namespace nav_world;
  const World world = loadWorld(world_file, kRobot | kReflectors | kSensors, kSensors);
  PipelineOptions o;
  o.localizer = fromWorld(world);
  return o;
}

PipelineOptions loadOptions(nav_ros_util::ParamLoader& p) {
  const std::string world_file = p.text("world_file", "");
  if (world_file.empty())
    throw nav_ros_util::ParamError("KALMAN_PARAM: parameter world_file is required", "world_file");
  PipelineOptions o = optionsFromWorld(world_file);
  auto& l = o.localizer;
  auto& n = l.noise;
  l.gate_chi2 = p.number("gate_chi2", l.gate_chi2, 0.1, 1000.0);
  l.association_gate_chi2 = p.number("association_gate_chi2", l.association_gate_chi2, 0.1, 1000.0);
  l.pose_gate_chi2 = p.number("pose_gate_chi2", l.pose_gate_chi2, 0.1, 1000.0);
  l.recovery_scans = p.integer("recovery_scans", l.recovery_scans, 1, 100);
  l.recovery_scans_translation =
      p.integer("recovery_scans_translation", l.recovery_scans_translation, 1, 100);
  l.recovery_heading_rad = p.number("recovery_heading_rad", l.recovery_heading_rad, 0.0, 3.2);
  l.triangulation_max_rms = p.number("triangulation_max_rms", l.triangulation_max_rms, 0.1, 100.0);
  l.global_gate_sigmas = p.number("global_gate_sigmas", l.global_gate_sigmas, 0.5, 10.0);
  l.history_s = p.number("history_s", l.history_s, 0.2, 30.0);
  l.reset_sigma_xy_m = p.number("reset_sigma_xy_m", l.reset_sigma_xy_m, 1e-4, 10.0);
  l.lost_sigma_xy_m = p.number("lost_sigma_xy_m", l.lost_sigma_xy_m, 0.0, 100.0);
  l.lost_sigma_theta_rad = p.number("lost_sigma_theta_rad", l.lost_sigma_theta_rad, 0.0, 10.0);
  l.recovery_prior_m = p.number("recovery_prior_m", l.recovery_prior_m, 0.0, 100.0);
  l.recovery_prior_rad = p.number("recovery_prior_rad", l.recovery_prior_rad, 0.0, 3.2);
  l.reset_sigma_theta_rad = p.number("reset_sigma_theta_rad", l.reset_sigma_theta_rad, 1e-5, 3.2);
  l.range_sigma_min_m = p.number("range_sigma_min_m", l.range_sigma_min_m, 1e-5, 1.0);
  l.exclude_moved = p.boolean("exclude_moved_reflectors", l.exclude_moved);
  l.health.moved_m = p.number("reflector_moved_m", l.health.moved_m, 0.002, 1.0);
  l.health.missing_after_s =
      p.number("reflector_missing_after_s", l.health.missing_after_s, 0.5, 600.0);
  l.health.window_s = p.number("reflector_window_s", l.health.window_s, 0.5, 600.0);
  n.wheel_m2_per_m = p.number("wheel_m2_per_m", n.wheel_m2_per_m, 0.0, 1.0);
  n.slip_xy_m2_per_s = p.number("slip_xy_m2_per_s", n.slip_xy_m2_per_s, 0.0, 1.0);
  n.slip_theta_rad2_per_s = p.number("slip_theta_rad2_per_s", n.slip_theta_rad2_per_s, 0.0, 1.0);
  n.wheel_scale_initial_var =
      p.number("wheel_scale_initial_var", n.wheel_scale_initial_var, 0.0, 0.01);
  n.wheel_scale_var_per_s = p.number("wheel_scale_var_per_s", n.wheel_scale_var_per_s, 0.0, 1e-4);
  o.map_frame = p.text("map_frame", o.map_frame);
  o.odom_frame = p.text("odom_frame", o.odom_frame);
  o.left_joint = p.text("left_joint", o.left_joint);
  o.right_joint = p.text("right_joint", o.right_joint);
  o.prediction_horizon_s = p.number("prediction_horizon_s", o.prediction_horizon_s, 0.0, 1.0);
  o.nav200_pose_mode =
      p.text("nav200_pose_mode", o.nav200_pose_mode, {"always", "fallback", "never"});
  o.fallback_after_s = p.number("fallback_after_s", o.fallback_after_s, 0.0, 60.0);
  o.publish_tf = p.boolean("publish_tf", o.publish_tf);
  p.rejectUnknown();
  try {
    l.validate();
  } catch (const ConfigError& e) {
    throw nav_ros_util::ParamError(std::string("KALMAN_PARAM: ") + e.what());
  }
  return o;
}

PipelineOptions loadOptions(const ros::NodeHandle& private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "KALMAN_PARAM");
  return loadOptions(p);
}

LocalizerPipeline::LocalizerPipeline(PipelineOptions options)
    : options_(std::move(options)), localizer_(options_.localizer) {}

void LocalizerPipeline::reject(const std::string& text) {
  ++rejected_;
  last_problem_ = text;
}

std::optional<LocalizerPipeline::Output> LocalizerPipeline::onJointState(
    const sensor_msgs::JointState& msg) {
  const auto sample = toWheelSample(msg, options_.left_joint, options_.right_joint);
  if (!sample) {
    reject("KALMAN_BAD_ODOM: /joint_states lacks " + options_.left_joint + " or " +
           options_.right_joint + " with position and velocity");
    return std::nullopt;
  }
  if (!localizer_.addWheels(*sample) || !localizer_.initialized()) return std::nullopt;
  Output out;
  const auto& ekf = localizer_.ekf();
  const StateMatrix covariance = localizer_.reportedCovariance();
  out.pose = toMsg(ekf.state(), covariance, msg.header.stamp, options_.map_frame);
  out.predicted =
      toMsg(localizer_.predictAhead(options_.prediction_horizon_s), covariance,
            msg.header.stamp + ros::Duration(options_.prediction_horizon_s), options_.map_frame);
  return out;
}

void LocalizerPipeline::onScan(const nav_stack_msgs::ReflectorScan& msg) {
  if (msg.header.frame_id != nav_world::frames::kNav200) {
    reject("KALMAN_BAD_SCAN: reflector scan in frame '" + msg.header.frame_id +
           "', expected nav200_link");
    return;
  }
  last_scan_s_ = msg.header.stamp.toSec();
  localizer_.addScan(toScan(msg));
}

void LocalizerPipeline::onNav200Pose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  if (options_.nav200_pose_mode == "never") return;
  if (msg.header.frame_id != options_.map_frame) {
    reject("KALMAN_BAD_NAV200_POSE: NAV200 pose in frame '" + msg.header.frame_id + "', expected " +
           options_.map_frame);
    return;
  }
  const double t = msg.header.stamp.toSec();
  if (options_.nav200_pose_mode == "fallback" && t - last_scan_s_ < options_.fallback_after_s)
    return;
  localizer_.addSensorPose(toSensorPose(msg));
}

void LocalizerPipeline::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
  if (msg.header.frame_id != options_.map_frame) {
    reject("KALMAN_BAD_POSE: initial pose in frame '" + msg.header.frame_id + "', expected " +
           options_.map_frame);
    return;
  }
  Eigen::Matrix3d cov = toCovariance3(msg.pose.covariance);
  // rviz sends a fixed covariance; a zero or broken one gets the reset covariance.
  if (!(cov.determinant() > 0.0) || !cov.allFinite()) {
    const auto& l = options_.localizer;
    cov = Eigen::Vector3d(l.reset_sigma_xy_m * l.reset_sigma_xy_m,
                          l.reset_sigma_xy_m * l.reset_sigma_xy_m,
                          l.reset_sigma_theta_rad * l.reset_sigma_theta_rad)
              .asDiagonal();
  }
  const double t = msg.header.stamp.isZero() ? localizer_.time() : msg.header.stamp.toSec();
  localizer_.setPose(t, toPose3(msg.pose.pose), cov);
}

}  // namespace nav_kalman
