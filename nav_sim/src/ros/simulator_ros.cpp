#include "simulator_ros.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_drivers/ros/conversions.h>
#include <nav_msgs/Odometry.h>
#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_world/common.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Time.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>

namespace nav_sim {
namespace {

constexpr char kTag[] = "SIM";

}  // namespace

SimulatorRos::SimulatorRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) : nh_(nh) {
  nav_ros_util::ParamLoader p(private_nh, "SIM_PARAM");
  const std::string world_file = p.text("world_file", "");
  if (world_file.empty())
    throw nav_ros_util::ParamError("SIM_PARAM: parameter world_file is required");
  SimOptions o;
  o.seed = static_cast<unsigned>(p.integer("seed", 1, 0, 1 << 30));
  o.nav200_report_ids = p.boolean("nav200_report_ids", false);
  // The oracle: obstacles published from the world as they come within sighting range.
  // Off by default (nav_tangent/ObstacleDetectorNodelet finds them in /scan and /sonar);
  // on for runs that leave detection out (hardware in the loop without a laser).
  obstacle_oracle_ = p.boolean("obstacle_oracle", false);
  o.sighting_range_m = p.number("sighting_range_m", o.sighting_range_m, 0.0, 100.0);
  real_time_factor_ = p.number("real_time_factor", 1.0, 0.0, 1000.0);
  wall_clock_ = p.boolean("wall_clock", false);
  clock_step_s_ = p.number("clock_step_s", 0.01, 0.001, 0.1);
  clock_publish_period_s_ = p.number("clock_publish_period_s", 0.01, 0.001, 1.0);
  command_timeout_s_ = p.number("command_timeout_s", 0.5, 0.01, 10.0);
  sync_period_s_ = p.number("sync_period_s", 0.0, 0.0, 1.0);
  sync_timeout_wall_s_ = p.number("sync_timeout_wall_s", 0.2, 0.001, 10.0);
  const bool laser = p.boolean("publish_laser", true);
  start_timeout_wall_s_ = p.number("start_timeout_wall_s", 30.0, 0.0, 600.0);
  idle_real_time_factor_ = p.number("idle_real_time_factor", 5.0, 0.1, 1000.0);
  start_subscribers_ = p.integer("start_subscribers", 1, 0, 100);
  // robot_state_publisher listens to /joint_states too: counting it among start_subscribers
  // started the clock before a recorder had /joint_states (a survey bag whose wheel data
  // began 2.6 s into the drive, CI at 3ef9db9).
  start_joint_state_subscribers_ =
      p.integer("start_joint_state_subscribers", start_subscribers_, 0, 100);
  start_detector_subscribers_ =
      p.integer("start_detector_subscribers", start_detector_subscribers_, 0, 100);
  detector_lag_s_ = p.number("detector_lag_s", 0.0, 0.0, 10.0);
  start_truth_subscribers_ = p.integer("start_truth_subscribers", 0, 0, 100);
  // Hardware in the loop (nav_hil/launch/hil.launch): wheel_cmd carries the emulated
  // motors' true speeds, and the base (odom -> base_link) is the LCM bridge's, not ours.
  o.wheels_follow_command = p.boolean("hardware_in_the_loop", false);
  publish_odom_tf_ = !o.wheels_follow_command;
  wheels_by_wall_time_ = o.wheels_follow_command && real_time_factor_ > 0.0;
  p.rejectUnknown();
  if (wall_clock_ && (real_time_factor_ != 1.0 || sync_period_s_ > 0.0)) {
    throw nav_ros_util::ParamError(
        "SIM_PARAM: wall_clock needs real_time_factor 1 and sync_period_s 0 (the stamps are "
        "wall times)");
  }
  using namespace nav_world;
  const World world = loadWorld(
      world_file,
      kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
      kGoal | kDisturbances);
  sim_ = std::make_unique<Simulator>(world, simOptionsFromWorld(world, o));
  sim_->enableLaser(laser);

  if (wall_clock_)
    epoch_pub_ = nh_.advertise<std_msgs::Time>("sim/epoch", 1, true);
  else
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 2000);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 2000);
  truth_pub_ = nh_.advertise<nav_msgs::Odometry>("ground_truth", 2000);
  nav200_scan_pub_ = nh_.advertise<nav_stack_msgs::ReflectorScan>("nav200/reflectors", 200);
  nav200_pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("nav200/pose", 200);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("sonar", 100);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 20);
  if (obstacle_oracle_)
    obstacles_pub_ = nh_.advertise<nav_stack_msgs::CircleObstacleArray>("obstacles", 1, true);
  world_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("world_markers", 1, true);
  publishWorldMarkers(world);
  subs_.push_back(nh_.subscribe("wheel_cmd", 10, &SimulatorRos::onWheelCmd, this));
  subs_.push_back(nh_.subscribe("cmd_vel", 10, &SimulatorRos::onCmdVel, this));
  if (detector_lag_s_ > 0.0 && !obstacle_oracle_)
    subs_.push_back(nh_.subscribe("obstacles", 10, &SimulatorRos::onObstacles, this));
  // Test input: disturbances on demand (soak runs place them where they want them).
  subs_.push_back(
      ros::NodeHandle(private_nh).subscribe("disturb", 10, &SimulatorRos::onDisturb, this));
  ROS_INFO(
      "%s: %s, %zu obstacles, %zu reflectors, real-time factor %s", kTag, world_file.c_str(),
      world.obstacles.size(), world.reflectors.size(),
      real_time_factor_ > 0 ? std::to_string(real_time_factor_).c_str() : "as fast as possible");
  thread_ = std::thread([this] { run(); });
}

SimulatorRos::~SimulatorRos() {
  running_ = false;
  command_arrived_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SimulatorRos::publishWorldMarkers(const nav_world::World& world) {
  // The room's walls and the reflectors, for rviz (latched, once).
  visualization_msgs::MarkerArray markers;
  visualization_msgs::Marker walls;
  walls.header.frame_id = map_frame_;
  walls.ns = "room";
  walls.type = visualization_msgs::Marker::LINE_STRIP;
  walls.pose.orientation.w = 1.0;
  walls.scale.x = 0.03;
  walls.color.a = 1.0;
  const auto& r = world.room;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{r.x_min_m, r.y_min_m},
                                                                   {r.x_max_m, r.y_min_m},
                                                                   {r.x_max_m, r.y_max_m},
                                                                   {r.x_min_m, r.y_max_m},
                                                                   {r.x_min_m, r.y_min_m}}) {
    geometry_msgs::Point p;
    p.x = x;
    p.y = y;
    walls.points.push_back(p);
  }
  markers.markers.push_back(walls);
  for (const auto& reflector : world.reflectors) {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.ns = "reflectors";
    m.id = reflector.id;
    m.type = visualization_msgs::Marker::CUBE;
    m.pose.position.x = reflector.position_m.x();
    m.pose.position.y = reflector.position_m.y();
    m.pose.position.z = 1.2;  // the NAV200's height
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = 0.08;
    m.scale.z = 0.3;
    m.color.b = 1.0;
    m.color.g = 0.5;
    m.color.a = 1.0;
    markers.markers.push_back(m);
  }
  world_pub_.publish(markers);
}

void SimulatorRos::onWheelCmd(const nav_stack_msgs::WheelSpeeds& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(msg.left) || !std::isfinite(msg.right)) {
    ROS_WARN_THROTTLE(5.0, "%s_BAD_COMMAND: non-finite wheel command ignored", kTag);
    return;
  }
  cmd_t_ = sim_time_;
  if (wheels_by_wall_time_) {
    // A stamp that is no wall time of now (a link that stamps otherwise): its arrival.
    constexpr double kMaxAgeS = 5.0;
    const double now = ros::WallTime::now().toSec();
    double wall = msg.header.stamp.toSec();
    if (!(std::abs(now - wall) <= kMaxAgeS)) wall = now;
    wheel_history_.add(wall, msg.left, msg.right);
    last_cmd_stamp_ = sim_time_;
    return;
  }
  cmd_left_ = msg.left;
  cmd_right_ = msg.right;
  last_cmd_stamp_ = msg.header.stamp.toSec();
  command_arrived_.notify_all();
}

void SimulatorRos::onDisturb(const std_msgs::String& msg) {
  std::vector<nav_world::Disturbance> list;
  try {
    list = nav_world::parseDisturbances(msg.data, "~disturb");
  } catch (const nav_world::WorldError& e) {
    ROS_WARN("%s_BAD_DISTURBANCE: %s; ignored", kTag, e.what());
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  pending_disturbances_.insert(pending_disturbances_.end(), list.begin(), list.end());
}

void SimulatorRos::onObstacles(const nav_stack_msgs::CircleObstacleArray& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_obstacles_stamp_ = std::max(last_obstacles_stamp_, msg.header.stamp.toSec());
  command_arrived_.notify_all();
}

void SimulatorRos::onCmdVel(const geometry_msgs::Twist& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(msg.linear.x) || !std::isfinite(msg.angular.z)) return;
  const double b = sim_->world().robot.wheel_base_m;
  cmd_left_ = msg.linear.x - 0.5 * b * msg.angular.z;
  cmd_right_ = msg.linear.x + 0.5 * b * msg.angular.z;
  cmd_t_ = sim_time_;
}

void SimulatorRos::run() {
  // The clock starts once the stack listens (a localizer on /joint_states and the NAV200,
  // a controller commanding): else the first seconds would pass before anyone sees them.
  const ros::WallTime wait_until = ros::WallTime::now() + ros::WallDuration(start_timeout_wall_s_);
  while (running_ && ros::ok() && ros::WallTime::now() < wait_until &&
         (joint_pub_.getNumSubscribers() < static_cast<uint32_t>(start_joint_state_subscribers_) ||
          nav200_scan_pub_.getNumSubscribers() < static_cast<uint32_t>(start_subscribers_) ||
          sonar_pub_.getNumSubscribers() < static_cast<uint32_t>(start_detector_subscribers_) ||
          truth_pub_.getNumSubscribers() < static_cast<uint32_t>(start_truth_subscribers_) ||
          subs_[0].getNumPublishers() == 0)) {
    ros::WallDuration(0.01).sleep();
  }
  if (subs_[0].getNumPublishers() == 0) {
    ROS_WARN("%s: nobody publishes /wheel_cmd after %.0f s; starting the clock anyway", kTag,
             start_timeout_wall_s_);
  }
  ros::WallDuration(0.2).sleep();  // let the connections settle
  const ros::WallTime wall_start = ros::WallTime::now();
  if (wall_clock_) {
    epoch_s_ = wall_start.toSec();
    std_msgs::Time epoch;
    epoch.data = ros::Time(epoch_s_);
    epoch_pub_.publish(epoch);
    ROS_INFO("%s: on the wall clock, sim time 0 at %.6f s (sim/epoch)", kTag, epoch_s_);
  }
  double next_sync = sync_period_s_;
  // Obstacle detection places its first reading only once its tf (the localizer's map ->
  // odom, robot_state_publisher's mounts) has connected: on a busy machine that took up to
  // 1 s of wall time, 5 s of a clock running free while the planner withheld the plan (the
  // scenario then ended "no plan"). In lock-step, the clock waits for detection's first
  // report at each sync period from kFirstReportAfterS on, for kFirstReportHoldWallS of wall
  // time at most (a stack without detection then runs as before).
  constexpr double kFirstReportAfterS = 0.5, kFirstReportHoldWallS = 10.0;
  const bool hold_for_detection =
      sync_period_s_ > 0.0 && detector_lag_s_ > 0.0 && !obstacle_oracle_;
  double next_clock = 0.0;
  while (running_ && ros::ok()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto d : pending_disturbances_) {
        d.t_s += sim_->time();  // "t" counts from now
        sim_->addDisturbance(d);
        ROS_INFO("%s: disturbance at %.2f s sim time (from ~disturb)", kTag, d.t_s);
      }
      pending_disturbances_.clear();
      // A base stops when commands stop (as a real motor controller's watchdog does).
      if (wheels_by_wall_time_ && !wheel_history_.empty()) {
        // The speeds at the middle of this step's wall time (nav_sim/wheel_history.h).
        const double wall_mid =
            wall_start.toSec() + (sim_->time() + 0.5 * clock_step_s_) / real_time_factor_;
        const WheelHistory::Speeds w = wheel_history_.at(wall_mid);
        cmd_left_ = w.left_mps;
        cmd_right_ = w.right_mps;
      }
      if (sim_->time() - cmd_t_ > command_timeout_s_)
        sim_->command(0.0, 0.0);
      else
        sim_->command(cmd_left_, cmd_right_);
    }
    sim_->step(clock_step_s_);
    sim_time_ = sim_->time();
    // /clock goes to every node over TCP (each has use_sim_time): publishing it less often
    // than the physics steps saves most of the wall time per step when running fast.
    if (!wall_clock_ && sim_->time() + 1e-9 >= next_clock) {
      rosgraph_msgs::Clock clock;
      clock.clock = ros::Time(sim_->time());
      clock_pub_.publish(clock);
      next_clock += clock_publish_period_s_;
    }
    publishOutputs();
    bool engaged = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      engaged = sim_->time() - cmd_t_ <= command_timeout_s_;
    }
    if (real_time_factor_ > 0.0) {
      const ros::WallTime due = wall_start + ros::WallDuration(sim_->time() / real_time_factor_);
      const ros::WallDuration wait = due - ros::WallTime::now();
      if (wait.toSec() > 0.0) wait.sleep();
    } else if (!engaged && sync_period_s_ > 0.0) {
      // Lock-step without a controller engaged yet (the robot not localized): run at
      // idle_real_time_factor so the localizer and planner have time to start.
      ros::WallDuration(clock_step_s_ / idle_real_time_factor_).sleep();
    }
    // Lock-step: each sync period, wait (a bounded wall time) for the controller's
    // command of that period, so the stack keeps up however fast the clock runs. Only
    // while a controller is engaged (a command in the last command_timeout_s): before
    // the robot is localized, or under teleop, the clock runs free. With detector_lag_s,
    // also for obstacle detection's report (/obstacles, stamped with the newest reading
    // it placed) to be at most that far behind: under load it would otherwise fall
    // behind a clock running many times real time (the planner stops a robot whose
    // detection is blind, a real robot's detector runs at real time). Not for a detector
    // that has not reported yet, or that is silent for kDetectorSilentS (it is blind; the
    // planner handles that).
    bool first_report_due = false;
    if (hold_for_detection && sim_->time() >= kFirstReportAfterS &&
        (ros::WallTime::now() - wall_start).toSec() < kFirstReportHoldWallS) {
      std::lock_guard<std::mutex> lock(mutex_);
      first_report_due = last_obstacles_stamp_ <= 0.0;
    }
    if (first_report_due && sim_->time() + 1e-9 >= next_sync) {
      std::unique_lock<std::mutex> lock(mutex_);
      command_arrived_.wait_for(lock, std::chrono::duration<double>(sync_timeout_wall_s_), [&] {
        return !running_ ||
               (last_obstacles_stamp_ > 0.0 && (!engaged || last_cmd_stamp_ >= next_sync - 1e-6));
      });
    } else if (sync_period_s_ > 0.0 && engaged && sim_->time() + 1e-9 >= next_sync) {
      constexpr double kDetectorSilentS = 2.0;
      std::unique_lock<std::mutex> lock(mutex_);
      command_arrived_.wait_for(lock, std::chrono::duration<double>(sync_timeout_wall_s_), [&] {
        const bool detector_ok = detector_lag_s_ <= 0.0 || last_obstacles_stamp_ <= 0.0 ||
                                 last_obstacles_stamp_ >= next_sync - detector_lag_s_ ||
                                 last_obstacles_stamp_ < next_sync - kDetectorSilentS;
        return !running_ || (last_cmd_stamp_ >= next_sync - 1e-6 && detector_ok);
      });
    }
    while (sync_period_s_ > 0.0 && next_sync <= sim_->time() + 1e-9) next_sync += sync_period_s_;
  }
}

void SimulatorRos::publishOutputs() {
  const auto& world = sim_->world();
  for (const auto& w : sim_->takeWheels()) {
    const ros::Time stamp = stampAt(w.t_s);
    nav_drivers::OdometryState o;
    o.t_s = w.t_s;
    o.left_rad = w.left_rad;
    o.right_rad = w.right_rad;
    o.left_radps = w.left_radps;
    o.right_radps = w.right_radps;
    o.x_m = w.odom.x;
    o.y_m = w.odom.y;
    o.yaw_rad = w.odom.yaw;
    o.v_mps = w.v_mps;
    o.omega_radps = w.omega_radps;
    joint_pub_.publish(nav_drivers::toJointState(o, stamp));
    const nav_msgs::Odometry odom = nav_drivers::toOdometry(o, stamp, odom_frame_, base_frame_);
    odom_pub_.publish(odom);
    if (publish_odom_tf_) tf_.sendTransform(nav_drivers::toTransform(odom));
    nav_msgs::Odometry truth;
    truth.header.stamp = stamp;
    truth.header.frame_id = map_frame_;
    truth.child_frame_id = base_frame_;
    const Pose2& p = sim_->truth();
    truth.pose.pose.position.x = p.x;
    truth.pose.pose.position.y = p.y;
    truth.pose.pose.orientation = nav_ros_util::yawToQuaternion(p.yaw);
    truth.twist.twist.linear.x = sim_->trueSpeed();
    truth.twist.twist.angular.z = sim_->trueTurnRate();
    truth_pub_.publish(truth);
  }
  for (const auto& s : sim_->takeScans()) {
    nav200_scan_pub_.publish(nav_drivers::toReflectorScan(
        s.range_m, s.bearing_rad, s.id, stampAt(std::max(s.stamp_s, 1e-6)), s.scan_time_s,
        nav_world::frames::kNav200));
  }
  for (const auto& pose : sim_->takePoses()) {
    if (pose.quality == 0) continue;  // invalid: the device reports no position
    nav200_pose_pub_.publish(nav_drivers::toPoseWithCovariance(
        pose.sensor.x, pose.sensor.y, pose.sensor.yaw, sim_->options().nav200_pose_sigma_m,
        sim_->options().nav200_pose_sigma_rad, stampAt(pose.t_s), map_frame_));
  }
  for (const auto& s : sim_->takeSonar()) {
    const auto& sonar = sim_->world().sonar;
    const sensor_msgs::Range r =
        nav_drivers::toRange(s.range_m, stampAt(s.t_s), nav_world::frames::sonar(s.index),
                             sonar.fov_rad, sonar.min_range_m, sonar.max_range_m);
    sonar_pub_.publish(r);
  }
  for (const auto& l : sim_->takeLaser()) {
    sensor_msgs::LaserScan scan;
    // The simulated scan takes all its beams at one instant (t_s), so it is stamped then,
    // with time_increment 0; the LMS291 driver stamps a real sweep at its middle.
    scan.header.stamp = stampAt(std::max(l.t_s, 1e-6));
    scan.header.frame_id = nav_world::frames::kLaser;
    scan.angle_min = static_cast<float>(-M_PI / 2);
    scan.angle_increment = static_cast<float>(sim_->world().laser.resolution_rad);
    scan.angle_max = static_cast<float>(
        scan.angle_min + scan.angle_increment * static_cast<float>(l.ranges.size() - 1));
    scan.scan_time = static_cast<float>(l.scan_time_s);
    scan.time_increment = 0.0f;
    scan.range_min = 0.1f;
    scan.range_max = static_cast<float>(sim_->world().laser.max_range_m);
    scan.ranges = l.ranges;
    scan_pub_.publish(scan);
  }
  if (sim_->sightingsChanged() && obstacle_oracle_) {
    nav_stack_msgs::CircleObstacleArray a;
    a.header.stamp = stampAt(sim_->time());
    a.header.frame_id = map_frame_;
    for (int i : sim_->sighted()) {
      nav_stack_msgs::CircleObstacle o;
      o.center.x = world.obstacles[static_cast<size_t>(i)].center_m.x();
      o.center.y = world.obstacles[static_cast<size_t>(i)].center_m.y();
      o.radius = world.obstacles[static_cast<size_t>(i)].radius_m;
      o.id = static_cast<uint32_t>(i);
      a.obstacles.push_back(o);
    }
    obstacles_pub_.publish(a);
  }
}

}  // namespace nav_sim
