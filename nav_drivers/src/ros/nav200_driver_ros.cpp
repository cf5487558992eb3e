#include "nav200_driver_ros.h"

#include <nav_drivers/ros/conversions.h>
#include <nav_ros_util/ros/params.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_world/common.h>
#include <nav_world/world.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace nav_drivers {
namespace {

constexpr char kParam[] = "NAV200_PARAM";
constexpr double kWarnEveryS = 2.0;       ///< per tag
constexpr double kPortWarnEveryS = 10.0;  ///< a missing port, retried every period
constexpr size_t kMaxReflectors = 256;    ///< the NAV200 numbers them with one byte

double wall() { return ros::WallTime::now().toSec(); }

}  // namespace

Nav200DriverRos::Nav200DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : updater_(nh, private_nh) {
  nav_ros_util::ParamLoader p(private_nh, kParam);
  landmark_ = p.text("protocol", "nav200", {"nav200", "nav350_landmark"}) == "nav350_landmark";
  Nav200SessionOptions nav200;
  Nav350SessionOptions nav350;
  sensor_frame_id_ = p.text("sensor_frame_id", nav_world::frames::kNav200);
  revolution_s_ = p.number("revolution_s", 0.125, 0.0, 2.0);
  nav350.angle_offset_rad = p.number("angle_offset_rad", nav350.angle_offset_rad, -7.0, 7.0);
  nav350.use_device_ids = p.boolean("use_device_ids", nav350.use_device_ids);
  const std::string port_path = p.text("port", "/dev/ttyS0");
  const int baud = p.integer("baud", 19200, 9600, 500000);
  rate_hz_ = p.number("rate_hz", rate_hz_, 0.1, 50.0);
  latency_s_ = p.number("latency_s", latency_s_, 0.0, 1.0);
  nav200.reply_timeout_s = nav350.reply_timeout_s =
      p.number("reply_timeout_s", nav200.reply_timeout_s, 0.01, 10.0);
  reconnect_period_s_ = p.number("reconnect_period_s", reconnect_period_s_, 0.05, 60.0);
  nav200.pose_sigma_m = p.number("pose_sigma_m", nav200.pose_sigma_m, 1e-5, 1.0);
  nav200.pose_sigma_rad = p.number("pose_sigma_rad", nav200.pose_sigma_rad, 1e-6, 1.0);
  nav200.min_quality = p.integer("min_quality", nav200.min_quality, 0, 100);
  nav200.use_speed = p.boolean("use_speed", nav200.use_speed);
  frame_id_ = p.text("frame_id", nav_world::frames::kMap);
  const std::string world_file = p.text("world_file", "");
  p.rejectUnknown();
  if (!world_file.empty()) {
    const auto world = nav_world::loadWorld(world_file, nav_world::kReflectors, 0);
    if (world.reflectors.size() > kMaxReflectors) {
      throw nav_ros_util::ParamError(std::string(kParam) + ": " + world_file + " has " +
                                     std::to_string(world.reflectors.size()) +
                                     " reflectors; the NAV200 holds 256");
    }
    for (size_t i = 0; i < world.reflectors.size(); ++i) {
      const auto& r = world.reflectors[i].position_m;
      nav200.reflectors.push_back({static_cast<uint8_t>(i), r.x(), r.y()});
    }
  }
  port_ = std::make_unique<SerialLink>(port_path, baud);
  auto log = [this](const std::string& tag, const std::string& text) { this->log(tag, text); };
  ros::NodeHandle n(nh);
  if (landmark_) {
    nav350_ = std::make_unique<Nav350Session>(*port_, nav350, log);
    reflectors_pub_ = n.advertise<nav_stack_msgs::ReflectorScan>("nav200/reflectors", 20);
  } else {
    nav200_ = std::make_unique<Nav200Session>(*port_, nav200, log);
    pose_pub_ = n.advertise<geometry_msgs::PoseWithCovarianceStamped>("nav200/pose", 20);
    odom_sub_ = n.subscribe("odom", 10, &Nav200DriverRos::onOdom, this);
  }
  updater_.setHardwareID((landmark_ ? "SICK NAV350 (landmark mode) on " : "SICK NAV200 on ") +
                         port_path);
  updater_.add(landmark_ ? "NAV350" : "NAV200", this, &Nav200DriverRos::diagnose);
  diag_timer_ = n.createTimer(ros::Duration(1.0),
                              [this](const ros::TimerEvent&) { updater_.force_update(); });
  thread_ = std::thread([this] { run(); });
  if (landmark_) {
    ROS_INFO("NAV350: %s at %d baud, landmark mode, revolution %.3f s", port_path.c_str(), baud,
             revolution_s_);
  } else {
    ROS_INFO("NAV200: %s at %d baud, %.1f Hz, %zu reflectors to download", port_path.c_str(), baud,
             rate_hz_, nav200.reflectors.size());
  }
}

Nav200DriverRos::~Nav200DriverRos() {
  running_ = false;
  session().stop();
  if (thread_.joinable()) thread_.join();
}

DeviceSession& Nav200DriverRos::session() const {
  if (landmark_) return *nav350_;
  return *nav200_;
}

void Nav200DriverRos::log(const std::string& tag, const std::string& text) {
  const double every = tag.size() > 5 && tag.compare(tag.size() - 5, 5, "_PORT") == 0
                           ? kPortWarnEveryS
                           : kWarnEveryS;
  const double now = wall();
  const auto last = last_warning_s_.find(tag);
  if (last != last_warning_s_.end() && now - last->second < every) return;
  last_warning_s_[tag] = now;
  ROS_WARN("%s: %s", tag.c_str(), text.c_str());
}

void Nav200DriverRos::onOdom(const nav_msgs::Odometry& msg) {
  if (!std::isfinite(msg.twist.twist.linear.x)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  speed_mps_ = msg.twist.twist.linear.x;
}

void Nav200DriverRos::pause(double s) const {
  const double until = wall() + s;
  while (running_ && wall() < until) {
    std::this_thread::sleep_for(std::chrono::duration<double>(std::min(0.05, until - wall())));
  }
}

void Nav200DriverRos::cyclePosition() {
  const double cycle_start = wall();
  double speed = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    speed = speed_mps_;
  }
  const auto fix = nav200_->requestPosition(speed);
  const ros::Time received = ros::Time::now();
  if (fix) {
    pose_pub_.publish(toPoseWithCovariance(fix->x_m, fix->y_m, fix->heading_rad, fix->sigma_m,
                                           fix->sigma_rad, before(received, latency_s_),
                                           frame_id_));
    std::lock_guard<std::mutex> lock(mutex_);
    ++published_;
  }
  pause(1.0 / rate_hz_ - (wall() - cycle_start));
}

void Nav200DriverRos::cycleLandmark() {
  const auto scan = nav350_->requestLandmarks();
  const ros::Time received = ros::Time::now();
  if (!scan) return;
  reflectors_pub_.publish(toReflectorScan(scan->range_m, scan->bearing_rad, scan->id,
                                          revolutionStart(received, latency_s_, revolution_s_),
                                          revolution_s_, sensor_frame_id_));
  std::lock_guard<std::mutex> lock(mutex_);
  ++published_;
}

void Nav200DriverRos::run() {
  const char* device = landmark_ ? "NAV350" : "NAV200";
  while (running_) {
    if (!session().connected()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        connected_ = false;
      }
      const bool ok = session().connect();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        connected_ = ok;
        counts_ = session().counts();
      }
      if (!ok) {
        pause(reconnect_period_s_);
        continue;
      }
      ROS_INFO("%s: %s on %s", device, landmark_ ? "landmark mode" : "positioning",
               port_->name().c_str());
    }
    if (landmark_) {
      cycleLandmark();
    } else {
      cyclePosition();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    counts_ = session().counts();
  }
}

void Nav200DriverRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  if (connected_) {
    status.summary(DiagnosticStatus::OK, landmark_ ? "landmark mode" : "positioning");
  } else {
    status.summary(DiagnosticStatus::ERROR,
                   std::string(landmark_ ? "NAV350" : "NAV200") + "_PORT: not connected");
  }
  status.add("port", port_->name());
  status.add("protocol", landmark_ ? "nav350_landmark" : "nav200");
  status.add(landmark_ ? "scans published" : "poses published", published_);
  for (const auto& [tag, n] : counts_) status.add(tag, n);
}

}  // namespace nav_drivers
