// scenario_monitor: records a simulated run (/ground_truth, /pose, /plan, /wheel_cmd;
// /obstacles and /scan when the world has obstacles not known in advance) until
// nav_sim::ScenarioJudge says it is over (reached, no plan, stopped short, time limit),
// then writes metrics.json (with end_reason) and the PNG images into out_dir and shuts
// down (run_scenario launches it as the required node). While it runs,
// out_dir/progress.json says how far it got (rewritten every progress_period_wall_s of
// wall time; run_scenario prints it).
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <nav_world/common.h>
#include <nav_world/world.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>
#include <std_msgs/Time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "nav_sim/message_sequence.h"
#include "nav_sim/metrics.h"
#include "nav_sim/render.h"
#include "nav_sim/scenario_judge.h"
#include "nav_sim/simulator.h"

namespace {

class Monitor {
 public:
  Monitor(ros::NodeHandle nh, const ros::NodeHandle& pnh) {
    nav_ros_util::ParamLoader p(pnh, "SCENARIO_PARAM");
    world_file_ = p.text("world_file", "");
    out_dir_ = p.text("out_dir", "");
    nav_sim::JudgeOptions judge;
    judge.timeout_s = p.number("timeout_s", judge.timeout_s, 1.0, 1e6);
    judge.goal_tolerance_m = p.number("goal_tolerance_m", judge.goal_tolerance_m, 0.001, 1.0);
    judge.waypoint_radius_m = p.number("waypoint_radius_m", judge.waypoint_radius_m, 0.01, 10.0);
    judge.no_plan_timeout_s = p.number("no_plan_timeout_s", judge.no_plan_timeout_s, 0.1, 1e6);
    judge.stall_timeout_s = p.number("stall_timeout_s", judge.stall_timeout_s, 0.1, 1e6);
    const double progress_period_wall_s = p.number("progress_period_wall_s", 1.0, 0.05, 60.0);
    // A simulator on the wall clock (its wall_clock parameter): stamps are wall times,
    // taken back to sim time by the epoch it latches on sim/epoch; readings stamped before
    // the epoch arrived are not recorded (said once in the log).
    wall_clock_ = p.boolean("wall_clock", false);
    // Detection metrics: an obstacle counts as sighted once laser beams within this
    // range end on it (nav_tangent's detector ignores hits beyond its laser_max_range_m).
    record_.sight_range_m = p.number("sight_range_m", 6.0, 0.1, 100.0);
    const double connect_timeout_wall_s = p.number("connect_timeout_wall_s", 20.0, 0.0, 600.0);
    p.rejectUnknown();
    if (world_file_.empty() || out_dir_.empty()) {
      throw nav_ros_util::ParamError("SCENARIO_PARAM: world_file and out_dir are required");
    }
    using namespace nav_world;
    world_ = loadWorld(
        world_file_,
        kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
        kDisturbances | kSensors);
    judge_ = std::make_unique<nav_sim::ScenarioJudge>(world_.route, judge);
    nav_sim::writeOccupancyImage(world_, out_dir_ + "/occupancy.png");
    progress_timer_ = nh.createWallTimer(ros::WallDuration(progress_period_wall_s),
                                         [this](const ros::WallTimerEvent&) { writeProgress(); });
    if (wall_clock_) subs_.push_back(nh.subscribe("sim/epoch", 1, &Monitor::onEpoch, this));
    subs_.push_back(nh.subscribe("pose", 1000, &Monitor::onPose, this));
    plan_sub_ = nh.subscribe("plan", 10, &Monitor::onPlan, this);
    subs_.push_back(nh.subscribe("wheel_cmd", 1000, &Monitor::onWheelCmd, this));
    bool unknown = false;
    for (const auto& o : world_.obstacles) unknown = unknown || !o.known;
    if (unknown) {
      record_.laser_mount_x_m = world_.laser.x_m;
      record_.sonar_fov_rad = world_.sonar.fov_rad;
      for (int i = 0; i < world_.sonar.count; ++i) {
        const nav_world::Pose2 m = nav_world::sonarMount(world_.sonar, i);
        record_.sonar_mounts.emplace_back(m.x_m, m.y_m, m.yaw_rad);
      }
      subs_.push_back(nh.subscribe("sonar", 1000, &Monitor::onSonar, this));
      obstacles_sub_ = nh.subscribe("obstacles", 100, &Monitor::onObstacles, this);
      subs_.push_back(nh.subscribe("scan", 100, &Monitor::onScan, this));
    }
    // Last: the simulator's clock waits for this subscriber (start_truth_subscribers),
    // and only once /plan and /obstacles have their publishers connected, so that the
    // clock also waits for the planner and the detector (or the simulator's oracle).
    // connect_timeout_wall_s is under the simulator's start_timeout_wall_s (30 s), which
    // would start the clock without the monitor. Else the monitor's connection to
    // the latched /plan could come after the first plans: on a busy machine (a CI run at
    // 23b676c) its first /plan was the run's last, made on the way (0 replans, a time
    // ratio from a plan shorter than the route). On the wall clock (the emulated robot)
    // that would not help: its devices answer from the start pose before the world's
    // clock starts, and the stack localizes and plans meanwhile, so the monitor listens
    // at once, and the plans made before it was connected count in plans_missed.
    if (wall_clock_) {
      subscribeTruth();
      return;
    }
    connect_start_ = ros::WallTime::now();
    connect_deadline_ = connect_start_ + ros::WallDuration(connect_timeout_wall_s);
    connect_timer_ = nh.createWallTimer(ros::WallDuration(0.01),
                                        [this](const ros::WallTimerEvent&) { awaitPublishers(); });
  }

 private:
  /// Subscribes /ground_truth once /plan (and /obstacles, when subscribed) have a
  /// publisher, or at the deadline (naming the topics without one).
  void awaitPublishers() {
    std::string awaited, missing;
    for (const auto* sub : {&plan_sub_, &obstacles_sub_}) {
      if (!*sub) continue;
      awaited += (awaited.empty() ? "" : ", ") + sub->getTopic();
      if (sub->getNumPublishers() == 0) missing += (missing.empty() ? "" : ", ") + sub->getTopic();
    }
    if (!missing.empty() && ros::WallTime::now() < connect_deadline_) return;
    connect_timer_.stop();
    const double waited = (ros::WallTime::now() - connect_start_).toSec();
    if (missing.empty()) {
      ROS_INFO("SCENARIO: %s connected after %.2f s; subscribing /ground_truth", awaited.c_str(),
               waited);
    } else {
      ROS_WARN("SCENARIO: nobody publishes %s after %.0f s; subscribing /ground_truth anyway",
               missing.c_str(), waited);
    }
    subscribeTruth();
  }

  void subscribeTruth() {
    truth_sub_ = ros::NodeHandle().subscribe("ground_truth", 1000, &Monitor::onTruth, this);
  }

  void onEpoch(const std_msgs::Time& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    epoch_s_ = msg.data.toSec();
    ROS_INFO("SCENARIO: the simulator's sim time 0 is wall time %.6f s", *epoch_s_);
    // A plan comes once (latched) and may come first: a route's only plan, released
    // before the epoch on a busy machine, left a run without plan metrics.
    if (plan_before_epoch_) {
      const nav_msgs::Path plan = *plan_before_epoch_;
      plan_before_epoch_.reset();
      recordPlan(plan);
    }
  }

  /// A stamp in sim time; nullopt before a wall-clock simulator's epoch arrived.
  std::optional<double> simTime(const ros::Time& stamp) {
    if (!wall_clock_) return stamp.toSec();
    if (!epoch_s_) {
      if (++before_epoch_ == 1) ROS_INFO("SCENARIO: readings before sim/epoch are not recorded");
      return std::nullopt;
    }
    return stamp.toSec() - *epoch_s_;
  }

  void onTruth(const nav_msgs::Odometry& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto sim_t = simTime(msg.header.stamp);
    if (!sim_t) return;
    const double t = *sim_t;
    if (record_.truth.empty()) {
      wall_start_ = ros::WallTime::now();
      sim_start_ = t;
    }
    const auto& p = msg.pose.pose;
    record_.truth.push_back({t, p.position.x, p.position.y, nav_ros_util::yawOf(p.orientation)});
    const auto verdict =
        judge_->onTruth(t, Eigen::Vector2d(p.position.x, p.position.y), msg.twist.twist.linear.x);
    if (verdict) finish(*verdict);
  }

  /// out_dir/progress.json, replaced whole (written aside, then renamed).
  void writeProgress() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_ || record_.truth.empty()) return;
    const auto& truth = record_.truth.back();
    double error = std::nan("");
    if (!record_.estimate.empty()) {
      const auto& e = record_.estimate.back();
      error = std::hypot(e.x - truth.x, e.y - truth.y);
    }
    const double wall = (ros::WallTime::now() - wall_start_).toSec();
    char text[256];
    std::snprintf(text, sizeof text,
                  "{\"t_s\": %.2f, \"to_go_m\": %.3f, \"error_m\": %.6f, "
                  "\"real_time_factor\": %.2f, \"waypoints_passed\": %zu}\n",
                  truth.t_s, judge_->distanceToGo(), std::isfinite(error) ? error : -1.0,
                  wall > 0.0 ? (truth.t_s - sim_start_) / wall : 0.0, judge_->waypointsPassed());
    const std::string path = out_dir_ + "/progress.json";
    std::ofstream(path + ".tmp") << text;
    std::rename((path + ".tmp").c_str(), path.c_str());
  }

  void onWheelCmd(const nav_stack_msgs::WheelSpeeds& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    record_.wheel_commands.push_back({*t, msg.left, msg.right});
  }

  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    const auto& p = msg.pose.pose;
    // The position's largest standard deviation: the 2x2 block's larger eigenvalue.
    const auto& c = msg.pose.covariance;
    const double mean = 0.5 * (c[0] + c[7]), half = 0.5 * (c[0] - c[7]);
    const double largest = mean + std::sqrt(half * half + c[1] * c[1]);
    record_.estimate.push_back({*t, p.position.x, p.position.y, nav_ros_util::yawOf(p.orientation),
                                std::sqrt(std::max(largest, 0.0))});
  }

  void onPlan(const nav_msgs::Path& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    // A plan lost in transport would leave the plan metrics wrong without saying so.
    switch (plan_sequence_.onMessage(msg.header.seq)) {
      case nav_sim::MessageSequence::Seen::kRepeated:
        return;  // latched, delivered again
      case nav_sim::MessageSequence::Seen::kAfterGap:
        ROS_ERROR(
            "SCENARIO: missed %u /plan message(s) before seq %u: replans and the time "
            "ratio are wrong",
            plan_sequence_.missed(), msg.header.seq);
        break;
      case nav_sim::MessageSequence::Seen::kRestarted:
        ROS_WARN("SCENARIO: /plan seq %u: the planner restarted (%u of its plans missed)",
                 msg.header.seq, plan_sequence_.missed());
        break;
      case nav_sim::MessageSequence::Seen::kNext:
        break;
    }
    if (wall_clock_ && !epoch_s_) {
      // The newest, recorded once the epoch comes; one with points that it replaces is a
      // plan the metrics miss as well.
      if (plan_before_epoch_ && !plan_before_epoch_->poses.empty()) ++replaced_before_epoch_;
      plan_before_epoch_ = msg;
    }
    record_.plans_missed = static_cast<int>(plan_sequence_.lost()) + replaced_before_epoch_;
    if (wall_clock_ && !epoch_s_) return;
    recordPlan(msg);
  }

  void recordPlan(const nav_msgs::Path& msg) {  // needs mutex_
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    std::vector<Eigen::Vector2d> pts;
    double length = 0.0;
    for (const auto& pose : msg.poses) {
      pts.emplace_back(pose.pose.position.x, pose.pose.position.y);
      if (pts.size() > 1) length += (pts.back() - pts[pts.size() - 2]).norm();
    }
    judge_->onPlan(*t, pts);
    // An empty /plan stops the robot (no path, or the planner withholds it while detection
    // is blind): the judge sees it; the metrics count and measure plans.
    if (pts.empty()) return;
    if (record_.plans.empty()) record_.planned_length_m = length;
    record_.plans.push_back(pts);
    record_.plan_times_s.push_back(*t);
  }

  void onObstacles(const nav_stack_msgs::CircleObstacleArray& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    nav_sim::DetectionSnapshot snap{*t, {}};
    for (const auto& o : msg.obstacles) snap.circles.emplace_back(o.center.x, o.center.y, o.radius);
    record_.detections.push_back(std::move(snap));
  }

  void onScan(const sensor_msgs::LaserScan& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    record_.scans.push_back({*t, msg.angle_min, msg.angle_increment, msg.ranges});
  }

  void onSonar(const sensor_msgs::Range& msg) {
    const int index = nav_world::frames::sonarIndex(msg.header.frame_id);
    if (index < 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto t = simTime(msg.header.stamp);
    if (!t) return;
    record_.sonar.push_back({*t, index, msg.range});
  }

  void finish(const nav_sim::Verdict& verdict) {
    done_ = true;
    record_.reached = verdict.reached;
    record_.reached_t_s = verdict.t_s;
    record_.end_reason = verdict.reason;
    record_.wall_s = (ros::WallTime::now() - wall_start_).toSec();
    record_.sim_s = record_.truth.back().t_s - sim_start_;
    const nav_sim::Metrics m = nav_sim::computeMetrics(world_, record_);
    std::ofstream(out_dir_ + "/metrics.json") << nav_sim::toJson(m);
    nav_sim::writePathImage(world_, record_, out_dir_ + "/path.png");
    nav_sim::writeErrorPlot(world_, record_, out_dir_ + "/localization_error.png");
    ROS_INFO(
        "SCENARIO: %s at %.2f s (%s), final error %.4f m, loc rms %.4f m, real-time factor %.1f; "
        "wrote %s",
        verdict.reached ? "reached" : "NOT reached", verdict.t_s, verdict.reason.c_str(),
        m.final_position_error_m, m.loc_rms_m, m.real_time_factor, out_dir_.c_str());
    ros::shutdown();
  }

  std::string world_file_, out_dir_;
  nav_world::World world_;
  ros::WallTimer progress_timer_;
  std::vector<ros::Subscriber> subs_;
  ros::Subscriber plan_sub_, obstacles_sub_, truth_sub_;
  ros::WallTimer connect_timer_;
  ros::WallTime connect_start_, connect_deadline_;
  std::mutex mutex_;  // guards everything below
  nav_sim::MessageSequence plan_sequence_;
  nav_sim::ScenarioRecord record_;
  std::unique_ptr<nav_sim::ScenarioJudge> judge_;
  bool done_ = false;
  bool wall_clock_ = false;
  std::optional<double> epoch_s_;  ///< wall_clock: the simulator's sim time 0 (wall time)
  long before_epoch_ = 0;
  std::optional<nav_msgs::Path> plan_before_epoch_;  ///< wall_clock: the newest plan before it
  int replaced_before_epoch_ = 0;  ///< wall_clock: plans with points replaced there
  double sim_start_ = 0.0;
  ros::WallTime wall_start_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "scenario_monitor");
  ros::NodeHandle nh, pnh("~");
  try {
    Monitor monitor(nh, pnh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("SCENARIO: %s", e.what());
    return 1;
  }
  return 0;
}
