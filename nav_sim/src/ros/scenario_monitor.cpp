// scenario_monitor: records a simulated run (/ground_truth, /pose, /plan; /obstacles and
// /scan when the world has obstacles not known in advance) until the robot
// has stopped at the goal or the time limit passes, then writes metrics.json and the PNG
// images into out_dir and shuts down (run_scenario launches it as the required node).
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/CircleObstacleArray.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/Range.h>

#include <cmath>
#include <fstream>
#include <mutex>
#include <string>

#include "nav_sim/metrics.h"
#include "nav_sim/render.h"
#include "nav_sim/simulator.h"

namespace {

class Monitor {
 public:
  Monitor(ros::NodeHandle nh, const ros::NodeHandle& pnh) {
    nav_ros_util::ParamLoader p(pnh, "SCENARIO_PARAM");
    world_file_ = p.text("world_file", "");
    out_dir_ = p.text("out_dir", "");
    timeout_s_ = p.number("timeout_s", 120.0, 1.0, 1e6);
    goal_tolerance_m_ = p.number("goal_tolerance_m", 0.02, 0.001, 1.0);
    waypoint_radius_m_ = p.number("waypoint_radius_m", 0.3, 0.01, 10.0);
    // Detection metrics: an obstacle counts as sighted once laser beams within this
    // range end on it (nav_tangent's detector ignores hits beyond its laser_max_range_m).
    record_.sight_range_m = p.number("sight_range_m", 6.0, 0.1, 100.0);
    p.rejectUnknown();
    if (world_file_.empty() || out_dir_.empty()) {
      throw nav_ros_util::ParamError("SCENARIO_PARAM: world_file and out_dir are required");
    }
    using namespace nav_world;
    world_ = loadWorld(
        world_file_,
        kRoom | kRobot | kStart | kGoal | kObstacles | kReflectors | kSensors | kDisturbances,
        kDisturbances | kSensors);
    nav_sim::writeOccupancyImage(world_, out_dir_ + "/occupancy.png");
    subs_.push_back(nh.subscribe("ground_truth", 1000, &Monitor::onTruth, this));
    subs_.push_back(nh.subscribe("pose", 1000, &Monitor::onPose, this));
    subs_.push_back(nh.subscribe("plan", 10, &Monitor::onPlan, this));
    bool unknown = false;
    for (const auto& o : world_.obstacles) unknown = unknown || !o.known;
    if (unknown) {
      const auto sim = nav_sim::simOptionsFromWorld(world_, nav_sim::SimOptions{});
      record_.laser_mount_x_m = sim.lms_mount_x_m;
      record_.sonar_fov_rad = sim.sonar_fov_rad;
      for (int i = 0; i < sim.sonar_count; ++i) {
        const nav_sim::Pose2 m = nav_sim::sonarMount(sim, i);
        record_.sonar_mounts.emplace_back(m.x, m.y, m.yaw);
      }
      subs_.push_back(nh.subscribe("sonar", 1000, &Monitor::onSonar, this));
      subs_.push_back(nh.subscribe("obstacles", 100, &Monitor::onObstacles, this));
      subs_.push_back(nh.subscribe("scan", 100, &Monitor::onScan, this));
    }
  }

 private:
  void onTruth(const nav_msgs::Odometry& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const double t = msg.header.stamp.toSec();
    if (record_.truth.empty()) {
      wall_start_ = ros::WallTime::now();
      sim_start_ = t;
    }
    const auto& p = msg.pose.pose;
    record_.truth.push_back({t, p.position.x, p.position.y, nav_ros_util::yawOf(p.orientation)});
    // The route's waypoints are passed in order (within waypoint_radius_m); the goal only
    // counts after all of them (a route may end where it began).
    while (next_waypoint_ + 1 < world_.route.size() &&
           std::hypot(p.position.x - world_.route[next_waypoint_].x(),
                      p.position.y - world_.route[next_waypoint_].y()) <= waypoint_radius_m_) {
      ++next_waypoint_;
    }
    const double to_goal =
        std::hypot(p.position.x - world_.goal().x(), p.position.y - world_.goal().y());
    // Reached: stopped (for 0.2 s) within the tolerance of the goal.
    if (next_waypoint_ + 1 == world_.route.size() && to_goal <= goal_tolerance_m_ &&
        std::abs(msg.twist.twist.linear.x) < 1e-3) {
      if (stopped_since_ < 0) stopped_since_ = t;
      if (t - stopped_since_ >= 0.2) finish(true, stopped_since_);
    } else {
      stopped_since_ = -1;
    }
    if (t >= timeout_s_) finish(false, t);
  }

  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto& p = msg.pose.pose;
    record_.estimate.push_back(
        {msg.header.stamp.toSec(), p.position.x, p.position.y, nav_ros_util::yawOf(p.orientation)});
  }

  void onPlan(const nav_msgs::Path& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    std::vector<Eigen::Vector2d> pts;
    double length = 0.0;
    for (const auto& pose : msg.poses) {
      pts.emplace_back(pose.pose.position.x, pose.pose.position.y);
      if (pts.size() > 1) length += (pts.back() - pts[pts.size() - 2]).norm();
    }
    if (record_.plans.empty()) record_.planned_length_m = length;
    record_.plans.push_back(pts);
    record_.plan_times_s.push_back(msg.header.stamp.toSec());
  }

  void onObstacles(const nav_stack_msgs::CircleObstacleArray& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    nav_sim::DetectionSnapshot snap{msg.header.stamp.toSec(), {}};
    for (const auto& o : msg.obstacles) snap.circles.emplace_back(o.center.x, o.center.y, o.radius);
    record_.detections.push_back(std::move(snap));
  }

  void onScan(const sensor_msgs::LaserScan& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    record_.scans.push_back(
        {msg.header.stamp.toSec(), msg.angle_min, msg.angle_increment, msg.ranges});
  }

  void onSonar(const sensor_msgs::Range& msg) {
    // Transducer index from the frame "sonar_<i>_link".
    const std::string& f = msg.header.frame_id;
    if (f.rfind("sonar_", 0) != 0) return;
    int index = -1;
    try {
      index = std::stoi(f.substr(6));
    } catch (const std::exception&) {
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    record_.sonar.push_back({msg.header.stamp.toSec(), index, msg.range});
  }

  void finish(bool reached, double t) {
    done_ = true;
    record_.reached = reached;
    record_.reached_t_s = t;
    record_.wall_s = (ros::WallTime::now() - wall_start_).toSec();
    record_.sim_s = record_.truth.back().t_s - sim_start_;
    const nav_sim::Metrics m = nav_sim::computeMetrics(world_, record_);
    std::ofstream(out_dir_ + "/metrics.json") << nav_sim::toJson(m);
    nav_sim::writePathImage(world_, record_, out_dir_ + "/path.png");
    nav_sim::writeErrorPlot(world_, record_, out_dir_ + "/localization_error.png");
    ROS_INFO(
        "SCENARIO: %s at %.2f s, final error %.4f m, loc rms %.4f m, real-time factor %.1f; wrote "
        "%s",
        reached ? "reached" : "NOT reached", t, m.final_position_error_m, m.loc_rms_m,
        m.real_time_factor, out_dir_.c_str());
    ros::shutdown();
  }

  std::string world_file_, out_dir_;
  double timeout_s_ = 120.0, goal_tolerance_m_ = 0.02, waypoint_radius_m_ = 0.3;
  size_t next_waypoint_ = 0;  ///< guarded by mutex_
  nav_world::World world_;
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;  // guards everything below
  nav_sim::ScenarioRecord record_;
  bool done_ = false;
  double stopped_since_ = -1.0, sim_start_ = 0.0;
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
