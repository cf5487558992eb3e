// The localizer's parameters through the strict loader, from a dictionary as the nodelet's
// private namespace holds it (no master): the shipped config/localizer.yaml loads and
// states the defaults; a robot's keys and the errors.
#include <gtest/gtest.h>
#include <nav_ros_util/ros/param_file.h>

#include <string>

#include "../src/ros/pipeline.h"

namespace nav_kalman {
namespace {

const std::string kWorld = std::string(NAV_WORLD_DIR) + "/fig9.yaml";

PipelineOptions load(const XmlRpc::XmlRpcValue& params) {
  nav_ros_util::ParamLoader p(params, "/localizer", "KALMAN_PARAM");
  return loadOptions(p);
}

XmlRpc::XmlRpcValue shipped() {
  XmlRpc::XmlRpcValue v = nav_ros_util::loadParamFile(NAV_KALMAN_CONFIG);
  v["world_file"] = kWorld;  // as localizer.launch sets it
  return v;
}

std::string error(const XmlRpc::XmlRpcValue& params) {
  try {
    load(params);
  } catch (const nav_ros_util::ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadOptions, TheShippedConfigStatesTheDefaults) {
  const PipelineOptions from_file = load(shipped());
  XmlRpc::XmlRpcValue world_only;
  world_only["world_file"] = kWorld;
  const PipelineOptions d = load(world_only);
  const auto& l = from_file.localizer;
  EXPECT_DOUBLE_EQ(l.gate_chi2, d.localizer.gate_chi2);
  EXPECT_DOUBLE_EQ(l.association_gate_chi2, d.localizer.association_gate_chi2);
  EXPECT_DOUBLE_EQ(l.pose_gate_chi2, d.localizer.pose_gate_chi2);
  EXPECT_EQ(l.recovery_scans, d.localizer.recovery_scans);
  EXPECT_EQ(l.recovery_scans_translation, d.localizer.recovery_scans_translation);
  EXPECT_DOUBLE_EQ(l.recovery_heading_rad, d.localizer.recovery_heading_rad);
  EXPECT_DOUBLE_EQ(l.triangulation_max_rms, d.localizer.triangulation_max_rms);
  EXPECT_DOUBLE_EQ(l.global_gate_sigmas, d.localizer.global_gate_sigmas);
  EXPECT_DOUBLE_EQ(l.history_s, d.localizer.history_s);
  EXPECT_DOUBLE_EQ(l.reset_sigma_xy_m, d.localizer.reset_sigma_xy_m);
  EXPECT_DOUBLE_EQ(l.reset_sigma_theta_rad, d.localizer.reset_sigma_theta_rad);
  EXPECT_DOUBLE_EQ(l.lost_sigma_xy_m, d.localizer.lost_sigma_xy_m);
  EXPECT_DOUBLE_EQ(l.lost_sigma_theta_rad, d.localizer.lost_sigma_theta_rad);
  EXPECT_DOUBLE_EQ(l.recovery_prior_m, d.localizer.recovery_prior_m);
  EXPECT_DOUBLE_EQ(l.recovery_prior_rad, d.localizer.recovery_prior_rad);
  EXPECT_DOUBLE_EQ(l.range_sigma_min_m, d.localizer.range_sigma_min_m);
  EXPECT_EQ(l.exclude_moved, d.localizer.exclude_moved);
  EXPECT_DOUBLE_EQ(l.health.moved_m, d.localizer.health.moved_m);
  EXPECT_DOUBLE_EQ(l.health.window_s, d.localizer.health.window_s);
  EXPECT_DOUBLE_EQ(l.health.missing_after_s, d.localizer.health.missing_after_s);
  EXPECT_DOUBLE_EQ(l.noise.wheel_m2_per_m, d.localizer.noise.wheel_m2_per_m);
  EXPECT_DOUBLE_EQ(l.noise.slip_xy_m2_per_s, d.localizer.noise.slip_xy_m2_per_s);
  EXPECT_DOUBLE_EQ(l.noise.slip_theta_rad2_per_s, d.localizer.noise.slip_theta_rad2_per_s);
  EXPECT_DOUBLE_EQ(l.noise.wheel_scale_initial_var, d.localizer.noise.wheel_scale_initial_var);
  EXPECT_DOUBLE_EQ(l.noise.wheel_scale_var_per_s, d.localizer.noise.wheel_scale_var_per_s);
  EXPECT_EQ(from_file.map_frame, d.map_frame);
  EXPECT_EQ(from_file.odom_frame, d.odom_frame);
  EXPECT_EQ(from_file.left_joint, d.left_joint);
  EXPECT_EQ(from_file.right_joint, d.right_joint);
  EXPECT_DOUBLE_EQ(from_file.prediction_horizon_s, d.prediction_horizon_s);
  EXPECT_EQ(from_file.nav200_pose_mode, d.nav200_pose_mode);
  EXPECT_DOUBLE_EQ(from_file.fallback_after_s, d.fallback_after_s);
  EXPECT_EQ(from_file.publish_tf, d.publish_tf);
  EXPECT_EQ(l.reflectors.size(), 8u);  // from the world file
}

TEST(LoadOptions, ARobotsKeys) {
  XmlRpc::XmlRpcValue v = shipped();
  nav_ros_util::setParam(&v, "nav200_pose_mode", nav_ros_util::parseParamValue("always", ""));
  nav_ros_util::setParam(&v, "history_s", nav_ros_util::parseParamValue("3", ""));  // an int
  nav_ros_util::setParam(&v, "publish_tf", nav_ros_util::parseParamValue("false", ""));
  const PipelineOptions o = load(v);
  EXPECT_EQ(o.nav200_pose_mode, "always");
  EXPECT_DOUBLE_EQ(o.localizer.history_s, 3.0);
  EXPECT_FALSE(o.publish_tf);
}

TEST(LoadOptions, ErrorsNameTheKey) {
  EXPECT_EQ(error(nav_ros_util::loadParamFile(NAV_KALMAN_CONFIG)),
            "KALMAN_PARAM: parameter world_file is required");
  XmlRpc::XmlRpcValue v = shipped();
  v["nav200_pose_mode"] = "sometimes";
  EXPECT_EQ(error(v),
            "KALMAN_PARAM: parameter /localizer/nav200_pose_mode = 'sometimes' is not one of "
            "the allowed values");
  v = shipped();
  v["gate_chi2"] = 0.01;
  EXPECT_EQ(error(v), "KALMAN_PARAM: parameter /localizer/gate_chi2 = 0.01 is outside [0.1, 1000]");
  v = shipped();
  v["gate_chi2"] = "1e-6";  // what `gate_chi2: 1e-6` is for roslaunch (YAML 1.1)
  EXPECT_EQ(error(v), "KALMAN_PARAM: parameter /localizer/gate_chi2 is not a number");
  v = shipped();
  v["publish_tf"] = "yes please";
  EXPECT_EQ(error(v), "KALMAN_PARAM: parameter /localizer/publish_tf is not a boolean");
  v = shipped();
  v["gate_chi"] = 13.8;
  EXPECT_EQ(error(v),
            "KALMAN_PARAM: parameter /localizer/gate_chi is not a parameter of this node");
}

}  // namespace
}  // namespace nav_kalman
