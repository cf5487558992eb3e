// soak_monitor: drives the world's route as laps for `minutes` of wall time (the planner
// plans the first lap from the world file; each next one is sent on /route when the last
// ended at the goal), sets off one Fig. 7 disturbance a lap, in turn the 0.5 s NAV200
// offset of 0.3 m and the 0.3 m / 10 deg pose jump (on the simulator's ~disturb, once the
// robot is half way along the first leg: away from the obstacles and the goal, which the
// paper's controller cannot come back to once pushed off it), and watches the run: every
// lap must end at the goal
// (nav_sim::ScenarioJudge per lap), the localization error must stay under 2 cm outside
// the 2 s after each disturbance, and no process of the launch may grow in resident
// memory, threads or open files (nav_sim/soak.h; /proc of roslaunch, its parent, and
// every process under it, every sample_period_wall_s). Writes out_dir/metrics.json (the summary:
// "reached" is whether the soak passed), out_dir/soak.png and out_dir/progress.json, then shuts
// down (launched as the required node of nav_sim/launch/soak.launch by scripts/soak.sh).
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nav_ros_util/ros/params.h>
#include <nav_world/common.h>
#include <nav_world/world.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include "nav_sim/metrics.h"
#include "nav_sim/scenario_judge.h"
#include "nav_sim/soak.h"

namespace {

constexpr char kSelf[] = "soak_monitor";  ///< the measuring tool: not in the resource rules

class SoakMonitor {
 public:
  SoakMonitor(ros::NodeHandle nh, const ros::NodeHandle& pnh) {
    nav_ros_util::ParamLoader p(pnh, "SOAK_PARAM");
    const std::string world_file = p.text("world_file", "");
    out_dir_ = p.text("out_dir", "");
    duration_wall_s_ = 60.0 * p.number("minutes", 60.0, 0.1, 10000.0);
    lap_timeout_s_ = p.number("lap_timeout_s", 180.0, 1.0, 1e5);
    const double sample_period = p.number("sample_period_wall_s", 10.0, 0.1, 600.0);
    // The warm-up: 5 minutes, or a third of a shorter soak.
    limits_.warmup_wall_s = std::min(300.0, duration_wall_s_ / 3.0);
    // A disturbance is requested at the sim time noted; the simulator applies it when its
    // thread next takes requests (one 10 ms step, or a few when the clock runs fast): the
    // 2 s start at the request and get 0.1 s for that.
    limits_.settle_s = 2.0 + 0.1;
    p.rejectUnknown();
    if (world_file.empty() || out_dir_.empty())
      throw nav_ros_util::ParamError("SOAK_PARAM: world_file and out_dir are required");
    using namespace nav_world;
    world_ = loadWorld(world_file, kRoom | kRobot | kStart | kGoal | kDisturbances, kDisturbances);
    for (const auto& d : world_.disturbances) disturbances_s_.push_back(d.t_s);
    route_pub_ = nh.advertise<nav_msgs::Path>("route", 1);
    disturb_pub_ = nh.advertise<std_msgs::String>("simulator/disturb", 10);
    subs_.push_back(nh.subscribe("ground_truth", 1000, &SoakMonitor::onTruth, this));
    subs_.push_back(nh.subscribe("pose", 1000, &SoakMonitor::onPose, this));
    subs_.push_back(nh.subscribe("plan", 10, &SoakMonitor::onPlan, this));
    sample_timer_ = nh.createWallTimer(ros::WallDuration(sample_period),
                                       [this](const ros::WallTimerEvent&) { sample(); });
    progress_timer_ = nh.createWallTimer(ros::WallDuration(1.0),
                                         [this](const ros::WallTimerEvent&) { writeProgress(); });
    startLap(0.0);
    ROS_INFO("SOAK: %.1f minutes of laps of %zu waypoints, one disturbance a lap",
             duration_wall_s_ / 60.0, world_.route.size());
  }

 private:
  void startLap(double t_s) {
    nav_sim::JudgeOptions o;
    o.timeout_s = t_s + lap_timeout_s_;
    judge_ = std::make_unique<nav_sim::ScenarioJudge>(world_.route, o);
    lap_start_s_ = t_s;
    disturbed_this_lap_ = false;
    if (laps_ == 0) return;  // the planner plans the first lap from the world file
    nav_msgs::Path route;
    route.header.frame_id = nav_world::frames::kMap;
    route.header.stamp = ros::Time(t_s);
    for (const auto& w : world_.route) {
      geometry_msgs::PoseStamped pose;
      pose.header = route.header;
      pose.pose.position.x = w.x();
      pose.pose.position.y = w.y();
      pose.pose.orientation.w = 1.0;
      route.poses.push_back(pose);
    }
    route_pub_.publish(route);
  }

  void onTruth(const nav_msgs::Odometry& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const double t = msg.header.stamp.toSec();
    if (!started_) {
      started_ = true;
      wall_start_ = ros::WallTime::now();
      sim_start_ = t;
    }
    sim_now_ = t;
    const auto& p = msg.pose.pose.position;
    truth_[msg.header.stamp] = Eigen::Vector2d(p.x, p.y);
    while (truth_.size() > 500) truth_.erase(truth_.begin());
    disturb(t, Eigen::Vector2d(p.x, p.y));
    const auto verdict = judge_->onTruth(t, Eigen::Vector2d(p.x, p.y), msg.twist.twist.linear.x);
    if (verdict) {
      if (!verdict->reached) {
        failures_.push_back("lap " + std::to_string(laps_ + 1) +
                            " missed its goal: " + verdict->reason);
        finish();
        return;
      }
      ++laps_;
      startLap(t);
    }
    if ((ros::WallTime::now() - wall_start_).toSec() >= duration_wall_s_) finish();
  }

  /// One disturbance a lap, half way along the first leg (from the start towards the
  /// first waypoint), the two kinds of Fig. 7 in turn.
  void disturb(double t_s, const Eigen::Vector2d& p) {
    if (disturbed_this_lap_ || world_.route.empty()) return;
    const Eigen::Vector2d a = world_.start.position(), b = world_.route.front();
    const Eigen::Vector2d ab = b - a;
    const double along = (p - a).dot(ab) / ab.squaredNorm();
    const double off = std::abs(ab.x() * (p - a).y() - ab.y() * (p - a).x()) / ab.norm();
    if (along < 0.5 || along > 0.9 || off > 0.2) return;
    disturbed_this_lap_ = true;
    std_msgs::String d;
    d.data = laps_ % 2 == 0 ? "[{t: 0.0, kind: measurement_offset, duration: 0.5, offset: 0.3}]"
                            : "[{t: 0.0, kind: pose_jump, dx: 0.3, dy: 0.0, dyaw_deg: 10.0}]";
    disturb_pub_.publish(d);
    disturbances_s_.push_back(t_s);
  }

  void onPose(const geometry_msgs::PoseWithCovarianceStamped& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    const auto truth = truth_.find(msg.header.stamp);
    if (truth == truth_.end()) return;
    const double e =
        (Eigen::Vector2d(msg.pose.pose.position.x, msg.pose.pose.position.y) - truth->second)
            .norm();
    last_error_m_ = e;
    sum_sq_ += e * e;
    ++count_;
    // At most one value a sim second (its largest, at its own time): a long soak's
    // record stays small.
    const double t = msg.header.stamp.toSec();
    if (errors_.empty() || std::floor(t) > error_second_) {
      error_second_ = std::floor(t);
      errors_.emplace_back(t, e);
    } else if (e > errors_.back().second) {
      errors_.back() = {t, e};
    }
  }

  void onPlan(const nav_msgs::Path& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_) return;
    std::vector<Eigen::Vector2d> pts;
    for (const auto& pose : msg.poses) pts.emplace_back(pose.pose.position.x, pose.pose.position.y);
    judge_->onPlan(msg.header.stamp.toSec(), pts);
  }

  void sample() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_ || !started_) return;
    const double wall = (ros::WallTime::now() - wall_start_).toSec();
    for (auto& s : nav_sim::sampleProcessTree(static_cast<int>(getppid()), wall))
      if (s.name != kSelf) samples_.push_back(std::move(s));
  }

  void writeProgress() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (done_ || !started_) return;
    const double wall = (ros::WallTime::now() - wall_start_).toSec();
    char text[256];
    std::snprintf(text, sizeof text,
                  "{\"t_s\": %.2f, \"to_go_m\": %.3f, \"error_m\": %.6f, "
                  "\"real_time_factor\": %.2f, \"waypoints_passed\": %zu, \"laps\": %d}\n",
                  sim_now_, judge_->distanceToGo(), last_error_m_,
                  wall > 0.0 ? (sim_now_ - sim_start_) / wall : 0.0, judge_->waypointsPassed(),
                  laps_);
    const std::string path = out_dir_ + "/progress.json";
    std::ofstream(path + ".tmp") << text;
    std::rename((path + ".tmp").c_str(), path.c_str());
  }

  void finish() {
    done_ = true;
    const double wall = (ros::WallTime::now() - wall_start_).toSec();
    for (auto& s : nav_sim::sampleProcessTree(static_cast<int>(getppid()), wall))
      if (s.name != kSelf) samples_.push_back(std::move(s));
    const auto trends = nav_sim::processTrends(samples_, limits_);
    for (const auto& f : nav_sim::soakFailures(trends, errors_, disturbances_s_, limits_))
      failures_.push_back(f);
    if (laps_ == 0) failures_.emplace_back("not one lap was completed");
    nav_sim::writeSoakPlot(samples_, errors_, disturbances_s_, limits_, out_dir_ + "/soak.png");
    writeSummary(trends, wall);
    ROS_INFO("SOAK: %s after %.1f min: %d laps, %zu failures; wrote %s",
             failures_.empty() ? "passed" : "FAILED", wall / 60.0, laps_, failures_.size(),
             out_dir_.c_str());
    for (const auto& f : failures_) ROS_ERROR("SOAK: %s", f.c_str());
    ros::shutdown();
  }

  void writeSummary(const std::vector<nav_sim::ProcessTrend>& trends, double wall) const {
    const auto quoted = nav_sim::jsonQuoted;
    double worst_outside = 0.0;
    for (const auto& [t, e] : errors_) {
      bool settling = false;
      for (const double d : disturbances_s_)
        settling = settling || (t >= d && t < d + limits_.settle_s);
      if (!settling) worst_outside = std::max(worst_outside, e);
    }
    int disturbances = 0;
    for (const double d : disturbances_s_) disturbances += d <= sim_now_ ? 1 : 0;
    std::ostringstream s;
    s << "{\n  \"reached\": " << (failures_.empty() ? "true" : "false") << ",\n";
    s << "  \"end_reason\": "
      << quoted(failures_.empty() ? "soak passed" : "soak failed: " + failures_.front()) << ",\n";
    s << "  \"wall_s\": " << wall << ",\n  \"sim_s\": " << sim_now_ - sim_start_ << ",\n";
    s << "  \"real_time_factor\": " << (wall > 0.0 ? (sim_now_ - sim_start_) / wall : 0.0) << ",\n";
    s << "  \"laps\": " << laps_ << ",\n  \"disturbances\": " << disturbances << ",\n";
    s << "  \"loc_rms_m\": "
      << (count_ > 0 ? std::sqrt(sum_sq_ / static_cast<double>(count_)) : 0.0) << ",\n";
    s << "  \"loc_max_outside_settle_m\": " << worst_outside << ",\n";
    s << "  \"warmup_wall_s\": " << limits_.warmup_wall_s << ",\n";
    s << "  \"failures\": [";
    for (size_t i = 0; i < failures_.size(); ++i) s << (i ? ", " : "") << quoted(failures_[i]);
    s << "],\n  \"processes\": [";
    for (size_t i = 0; i < trends.size(); ++i) {
      const auto& t = trends[i];
      s << (i ? ",\n    " : "\n    ") << "{\"name\": " << quoted(t.name)
        << ", \"rss_mb_at_warmup\": " << t.rss_mb_at_warmup << ", \"rss_mb_end\": " << t.rss_mb_end
        << ", \"rss_growth\": " << t.rss_growth << ", \"threads\": [" << t.threads_first << ", "
        << t.threads_last << "], \"fds\": [" << t.fds_first << ", " << t.fds_last << "]}";
    }
    s << "]\n}\n";
    std::ofstream(out_dir_ + "/metrics.json") << s.str();
  }

  std::string out_dir_;
  double duration_wall_s_ = 3600.0, lap_timeout_s_ = 180.0;
  nav_world::World world_;
  std::vector<double> disturbances_s_;
  nav_sim::SoakLimits limits_;
  ros::Publisher route_pub_, disturb_pub_;
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer sample_timer_, progress_timer_;
  std::mutex mutex_;  // guards everything below
  std::unique_ptr<nav_sim::ScenarioJudge> judge_;
  std::map<ros::Time, Eigen::Vector2d> truth_;  ///< the latest true positions by stamp
  std::vector<std::pair<double, double>> errors_;
  std::vector<nav_sim::ProcessSample> samples_;
  std::vector<std::string> failures_;
  double lap_start_s_ = 0.0, sim_start_ = 0.0, sim_now_ = 0.0, last_error_m_ = -1.0;
  double sum_sq_ = 0.0, error_second_ = -1.0;
  long count_ = 0;
  int laps_ = 0;
  bool started_ = false, done_ = false, disturbed_this_lap_ = false;
  ros::WallTime wall_start_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "soak_monitor");
  ros::NodeHandle nh, pnh("~");
  try {
    SoakMonitor monitor(nh, pnh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("SOAK: %s", e.what());
    return 1;
  }
  return 0;
}
