#include "controller_ros.h"

#include <nav_ros_util/ros/params.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <nav_world/world.h>

#include <cmath>

#include "conversions.h"

namespace nav_fuzzy {
namespace {
constexpr char kTag[] = "FUZZY";
}

ControllerRosOptions ControllerRos::loadOptions(const ros::NodeHandle& private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "FUZZY_PARAM");
  ControllerRosOptions o;
  o.fll_file = p.text("fll_file", "");
  if (o.fll_file.empty())
    throw nav_ros_util::ParamError("FUZZY_PARAM: parameter fll_file is required");
  o.world_file = p.text("world_file", "");
  if (o.world_file.empty())
    throw nav_ros_util::ParamError("FUZZY_PARAM: parameter world_file is required");
  o.table_cells_per_piece = p.integer("table_cells_per_piece", o.table_cells_per_piece, 1, 1000);
  auto& c = o.controller;
  c.mode = *modeFromString(p.text("mode", "track", {"track", "paper"}));
  c.corner_rad = p.number("corner_rad", c.corner_rad, 0.01, 3.0);
  c.profile_margin = p.number("profile_margin", c.profile_margin, 0.1, 1.0);
  c.lookahead_m = p.number("lookahead_m", c.lookahead_m, 0.01, 2.0);
  c.goal_tolerance_m = p.number("goal_tolerance_m", c.goal_tolerance_m, 0.001, 1.0);
  c.stop_distance_m = p.number("stop_distance_m", c.stop_distance_m, 0.0001, 1.0);
  o.control_rate_hz = p.number("control_rate_hz", o.control_rate_hz, 1.0, 1000.0);
  o.trigger = p.text("trigger", o.trigger, {"pose", "timer"});
  o.pose_timeout_s = p.number("pose_timeout_s", o.pose_timeout_s, 0.01, 10.0);
  o.predicted_pose_timeout_s =
      p.number("predicted_pose_timeout_s", o.predicted_pose_timeout_s, 0.0, 10.0);
  o.plan_timeout_s = p.number("plan_timeout_s", o.plan_timeout_s, 0.0, 3600.0);
  o.map_frame = p.text("map_frame", o.map_frame);
  o.base_frame = p.text("base_frame", o.base_frame);
  p.rejectUnknown();
  // The robot's geometry and limits: the world file's robot section, nowhere else.
  try {
    const auto world = nav_world::loadWorld(o.world_file, nav_world::kRobot);
    c.max_wheel_speed_mps = world.robot.max_wheel_speed_mps;
    c.max_wheel_accel_mps2 = world.robot.max_wheel_accel_mps2;
    o.wheel_base_m = c.wheel_base_m = world.robot.wheel_base_m;
  } catch (const nav_world::WorldError& e) {
    throw nav_ros_util::ParamError(std::string("FUZZY_WORLD: ") + e.what());
  }
  try {
    o.controller.validate();
  } catch (const ConfigError& e) {
    throw nav_ros_util::ParamError(std::string("FUZZY_PARAM: ") + e.what());
  }
  return o;
}

ControllerRos::ControllerRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : options_(loadOptions(private_nh)), nh_(nh), diagnostics_(nh, private_nh) {
  {
    FuzzyEngine engine(options_.fll_file);  // throws FllError naming the problem
    const ros::WallTime t0 = ros::WallTime::now();
    controller_ = std::make_unique<Controller>(
        LookupTable::compile(engine, options_.table_cells_per_piece), options_.controller);
    ROS_INFO("%s: look-up table %dx%d from %s in %.2f s", kTag, controller_->table().columns(),
             controller_->table().rows(), options_.fll_file.c_str(),
             (ros::WallTime::now() - t0).toSec());
  }
  wheel_pub_ = nh_.advertise<nav_stack_msgs::WheelSpeeds>("wheel_cmd", 10);
  twist_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  subs_.push_back(nh_.subscribe("plan", 1, &ControllerRos::onPlan, this));
  subs_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pose", 10, [this](const auto& m) { onPose(*m, false); }));
  subs_.push_back(nh_.subscribe<geometry_msgs::PoseWithCovarianceStamped>(
      "pose_predicted", 10, [this](const auto& m) { onPose(*m, true); }));
  diagnostics_.setHardwareID("nav_fuzzy");
  diagnostics_.add("controller", this, &ControllerRos::diagnose);
  timer_ =
      nh_.createTimer(ros::Duration(1.0 / options_.control_rate_hz), &ControllerRos::onTimer, this);
  diagnostics_timer_ = nh_.createTimer(
      ros::Duration(1.0), [this](const ros::TimerEvent&) { diagnostics_.force_update(); });
}

void ControllerRos::onPlan(const nav_msgs::Path& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!msg.poses.empty() && msg.header.frame_id != options_.map_frame) {
    ++rejected_inputs_;
    ROS_ERROR("%s_BAD_PLAN: plan in frame '%s', expected '%s'; stopping", kTag,
              msg.header.frame_id.c_str(), options_.map_frame.c_str());
    controller_->setPath({});
    return;
  }
  auto points = toPoints(msg);
  for (const auto& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      ++rejected_inputs_;
      ROS_ERROR("%s_BAD_PLAN: plan with a non-finite point; stopping", kTag);
      points.clear();
      break;
    }
  }
  controller_->setPath(points);
  plan_stamp_ = ros::Time::now();
  state_ = points.empty() ? "no plan: stopped" : "following a plan";
}

void ControllerRos::onPose(const geometry_msgs::PoseWithCovarianceStamped& msg, bool predicted) {
  const Pose2 pose = toPose2(msg.pose.pose);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.header.frame_id != options_.map_frame || !std::isfinite(pose.x_m) ||
        !std::isfinite(pose.y_m) || !std::isfinite(pose.yaw_rad)) {
      ++rejected_inputs_;
      ROS_WARN_THROTTLE(5.0, "%s_BAD_POSE: pose in frame '%s' or not finite; ignored", kTag,
                        msg.header.frame_id.c_str());
      return;
    }
    const ros::Time stamp = msg.header.stamp.isZero() ? ros::Time::now() : msg.header.stamp;
    if (predicted) {
      predicted_ = pose;
      predicted_stamp_ = stamp;
      return;
    }
    pose_ = pose;
    pose_stamp_ = stamp;
  }
  // trigger "pose": one control step per filtered pose (at the odometry rate), stamped
  // with the pose's time, so the loop runs as fast as the poses come.
  if (options_.trigger == "pose")
    control(msg.header.stamp.isZero() ? ros::Time::now() : msg.header.stamp);
}

void ControllerRos::onTimer(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  if (options_.trigger == "timer") {
    control(now);
    return;
  }
  // trigger "pose": the timer only stops the robot when the poses stop.
  bool stale = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stale =
        controller_->hasPath() && (!pose_ || (now - pose_stamp_).toSec() > options_.pose_timeout_s);
  }
  if (stale) control(now);
}

void ControllerRos::control(const ros::Time& now) {
  Command command;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double dt = last_step_.isZero() || now <= last_step_ ? 1.0 / options_.control_rate_hz
                                                               : (now - last_step_).toSec();
    last_step_ = now;
    const bool pose_fresh = pose_ && (now - pose_stamp_).toSec() <= options_.pose_timeout_s;
    const bool plan_fresh =
        options_.plan_timeout_s <= 0.0 ||
        (!plan_stamp_.isZero() && (now - plan_stamp_).toSec() <= options_.plan_timeout_s);
    if (!controller_->hasPath()) {
      command = controller_->stop();
    } else if (!pose_fresh || !plan_fresh) {
      command = controller_->stop();
      ++stale_stops_;
      state_ = !pose_fresh ? "pose stale: stopped" : "plan stale: stopped";
      ROS_WARN_THROTTLE(2.0, "%s_STALE: %s", kTag, state_.c_str());
    } else {
      // The paper's (k+1) estimate when it is fresh, else the filtered pose.
      const bool use_predicted =
          predicted_ && (now - predicted_stamp_).toSec() <= options_.predicted_pose_timeout_s;
      const int retries = controller_->goalRetries();
      command = controller_->step(use_predicted ? *predicted_ : *pose_, dt);
      state_ = command.goal_reached ? "goal reached" : "following a plan";
      if (controller_->goalRetries() != retries) {
        ROS_WARN("%s_GOAL_SHORT: stopped %.3f m from the goal (tolerance %.3f m): driving on", kTag,
                 command.d_g_m, controller_->options().goal_tolerance_m);
      }
    }
    last_command_ = command;
  }
  publish(command, now);
}

void ControllerRos::publish(const Command& command, const ros::Time& stamp) {
  nav_stack_msgs::WheelSpeeds wheels;
  wheels.header.stamp = stamp;
  wheels.header.frame_id = options_.base_frame;
  wheels.left = command.left_mps;
  wheels.right = command.right_mps;
  wheel_pub_.publish(wheels);
  twist_pub_.publish(toTwist(command.left_mps, command.right_mps, options_.wheel_base_m));
}

void ControllerRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool stale = state_.find("stale") != std::string::npos;
  status.summary(
      stale ? diagnostic_msgs::DiagnosticStatus::WARN : diagnostic_msgs::DiagnosticStatus::OK,
      state_);
  status.add("theta_e_deg", last_command_.theta_e_deg);
  status.add("d_g_m", last_command_.d_g_m);
  status.add("cross_track_m", last_command_.cross_track_m);
  status.add("left_mps", last_command_.left_mps);
  status.add("right_mps", last_command_.right_mps);
  status.add("stale_stops", stale_stops_);
  status.add("rejected_inputs", rejected_inputs_);
  status.add("goal_retries", controller_->goalRetries());
  status.add("rejoins", controller_->rejoins());
}

}  // namespace nav_fuzzy
