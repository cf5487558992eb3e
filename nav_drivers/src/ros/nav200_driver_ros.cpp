#include "nav200_driver_ros.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/ReflectorScan.h>
#include <nav_world/common.h>
#include <nav_world/world.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace nav_drivers {
namespace {

constexpr char kTag[] = "NAV200";

double wall() { return ros::WallTime::now().toSec(); }

}  // namespace

Nav200DriverRos::Nav200DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : updater_(nh, private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "NAV200_PARAM");
  landmark_ = p.text("protocol", "nav200", {"nav200", "nav350_landmark"}) == "nav350_landmark";
  sensor_frame_id_ = p.text("sensor_frame_id", sensor_frame_id_);
  revolution_s_ = p.number("revolution_s", 0.125, 0.0, 2.0);
  angle_offset_rad_ = p.number("angle_offset_rad", 0.0, -7.0, 7.0);
  use_device_ids_ = p.boolean("use_device_ids", false);
  port_path_ = p.text("port", "/dev/ttyS0");
  baud_ = p.integer("baud", 19200, 9600, 500000);
  rate_hz_ = p.number("rate_hz", 8.0, 0.1, 50.0);
  latency_s_ = p.number("latency_s", 0.0, 0.0, 1.0);
  reply_timeout_s_ = p.number("reply_timeout_s", 0.5, 0.01, 10.0);
  reconnect_period_s_ = p.number("reconnect_period_s", 1.0, 0.05, 60.0);
  pose_sigma_m_ = p.number("pose_sigma_m", 0.005, 1e-5, 1.0);
  pose_sigma_rad_ = p.number("pose_sigma_rad", 0.002, 1e-6, 1.0);
  min_quality_ = p.integer("min_quality", 30, 0, 100);
  use_speed_ = p.boolean("use_speed", true);
  frame_id_ = p.text("frame_id", nav_world::frames::kMap);
  const std::string world_file = p.text("world_file", "");
  p.rejectUnknown();
  if (!world_file.empty()) {
    const auto world = nav_world::loadWorld(world_file, nav_world::kReflectors, 0);
    for (size_t i = 0; i < world.reflectors.size(); ++i) {
      const auto& r = world.reflectors[i];
      if (i > 255) throw nav_ros_util::ParamError("NAV200_PARAM: more than 256 reflectors");
      reflectors_.push_back({static_cast<uint8_t>(i), r.position_m.x(), r.position_m.y()});
    }
  }
  ros::NodeHandle n(nh);
  if (landmark_) {
    reflectors_pub_ = n.advertise<nav_stack_msgs::ReflectorScan>("nav200/reflectors", 20);
  } else {
    pose_pub_ = n.advertise<geometry_msgs::PoseWithCovarianceStamped>("nav200/pose", 20);
    odom_sub_ = n.subscribe("odom", 10, &Nav200DriverRos::onOdom, this);
  }
  updater_.setHardwareID((landmark_ ? "SICK NAV350 (landmark mode) on " : "SICK NAV200 on ") +
                         port_path_);
  updater_.add(landmark_ ? "NAV350" : "NAV200", this, &Nav200DriverRos::diagnose);
  diag_timer_ =
      n.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) { updater_.update(); });
  thread_ = std::thread([this] { run(); });
  if (landmark_) {
    ROS_INFO("%s: %s at %d baud, NAV350 landmark mode, revolution %.3f s", kTag, port_path_.c_str(),
             baud_, revolution_s_);
  } else {
    ROS_INFO("%s: %s at %d baud, %.1f Hz, %zu reflectors to download", kTag, port_path_.c_str(),
             baud_, rate_hz_, reflectors_.size());
  }
}

Nav200DriverRos::~Nav200DriverRos() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void Nav200DriverRos::count(const std::string& tag) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_[tag];
}

void Nav200DriverRos::onOdom(const nav_msgs::Odometry& msg) {
  if (!std::isfinite(msg.twist.twist.linear.x)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  v_mps_ = msg.twist.twist.linear.x;
}

std::optional<nav200::Telegram> Nav200DriverRos::transact(const nav200::Telegram& request,
                                                          double timeout_s) {
  if (!port_.write(nav200::encode(request))) return std::nullopt;
  const double deadline = wall() + timeout_s;
  while (running_ && port_.isOpen() && wall() < deadline) {
    const auto bytes = port_.read(256, 20);
    for (auto& t : parser_.feed(bytes.data(), bytes.size())) {
      if (t.function == 'E') {
        if (const auto e = nav200::decodeError(t)) {
          ROS_WARN("%s_DEVICE_ERROR: %s", kTag, nav200::describe(*e).c_str());
        }
        count("NAV200_DEVICE_ERROR");
        return t;
      }
      if (t.mode == request.mode) return t;
      count("NAV200_UNEXPECTED_TELEGRAM");
    }
  }
  return std::nullopt;
}

bool Nav200DriverRos::initialise() {
  // (1) standby, (2) the reflector table, (3) positioning mode; each answered in kind.
  auto expect = [this](const nav200::Telegram& req, const char* what) {
    for (int attempt = 0; attempt < 3; ++attempt) {
      const auto r = transact(req, reply_timeout_s_);
      if (r && r->function == req.function) return true;
      if (!port_.isOpen()) return false;
    }
    ROS_WARN("%s_INIT: no answer to %s", kTag, what);
    return false;
  };
  if (!expect(nav200::standbyRequest(), "standby")) return false;
  if (!reflectors_.empty()) {
    if (!expect(nav200::downloadModeRequest(), "download mode")) return false;
    for (const auto& r : reflectors_) {
      if (!expect(nav200::downloadReflectorRequest(0, r.number, r.x_m, r.y_m), "reflector")) {
        return false;
      }
    }
  }
  return expect(nav200::positioningModeRequest(), "positioning mode");
}

void Nav200DriverRos::handlePosition(const nav200::Position& p, const ros::Time& received) {
  if (p.quality == nav200::kQualityNoPosition || p.quality == nav200::kQualityInvalid) {
    count("NAV200_INVALID");
    ROS_WARN_THROTTLE(2.0, "%s_INVALID: no position (quality flag 0x%02X, %d reflectors)", kTag,
                      p.quality, p.reflectors);
    return;
  }
  if (!p.valid() || p.quality < min_quality_) {
    count("NAV200_LOW_QUALITY");
    ROS_WARN_THROTTLE(2.0, "%s_LOW_QUALITY: quality %d (min %d), %d reflectors: not published",
                      kTag, p.quality, min_quality_, p.reflectors);
    return;
  }
  geometry_msgs::PoseWithCovarianceStamped msg;
  msg.header.stamp = received - ros::Duration(latency_s_);
  msg.header.frame_id = frame_id_;
  msg.pose.pose.position.x = p.x_m;
  msg.pose.pose.position.y = p.y_m;
  msg.pose.pose.orientation = nav_ros_util::yawToQuaternion(p.heading_rad);
  // Quality 100 -> the configured sigmas; lower quality -> proportionally larger.
  const double scale = 100.0 / std::max(1, p.quality);
  const double sxy = pose_sigma_m_ * scale, sth = pose_sigma_rad_ * scale;
  msg.pose.covariance[0] = msg.pose.covariance[7] = sxy * sxy;
  msg.pose.covariance[35] = sth * sth;
  msg.pose.covariance[14] = msg.pose.covariance[21] = msg.pose.covariance[28] = 1e6;
  pose_pub_.publish(msg);
  std::lock_guard<std::mutex> lock(mutex_);
  heading_rad_ = p.heading_rad;
  ++published_;
}

bool Nav200DriverRos::initialiseLandmark() {
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto r =
        colaTransact(nav350::changeStateRequest(nav350::kStateLandmark), reply_timeout_s_);
    if (r) {
      if (const auto a = nav350::decodeChangeState(*r)) {
        if (a->error == 0 && a->state == nav350::kStateLandmark) return true;
        ROS_WARN("%s_INIT: landmark state refused (error %d, state %d)", kTag, a->error, a->state);
      }
    }
    if (!port_.isOpen()) return false;
  }
  ROS_WARN("%s_INIT: no answer to the landmark state request", kTag);
  return false;
}

std::optional<nav350::Tokens> Nav200DriverRos::colaTransact(const nav350::Tokens& request,
                                                            double timeout_s) {
  if (!port_.write(nav350::encode(request))) return std::nullopt;
  const double deadline = wall() + timeout_s;
  while (running_ && port_.isOpen() && wall() < deadline) {
    const auto bytes = port_.read(1024, 20);
    for (auto& t : cola_parser_.feed(bytes.data(), bytes.size())) {
      if (const auto code = nav350::decodeRefusal(t)) {
        ROS_WARN("%s_DEVICE_ERROR: %s refused: %s", kTag, request[1].c_str(),
                 nav350::describeError(*code).c_str());
        count("NAV350_REFUSED");
        return t;
      }
      if (t.size() >= 2 && t[0] == "sAN" && t[1] == request[1]) return t;
      count("NAV350_UNEXPECTED_TELEGRAM");
    }
  }
  return std::nullopt;
}

void Nav200DriverRos::handleLandmarks(const nav350::LandmarkData& d, const ros::Time& received) {
  if (d.error != 0) {
    count("NAV350_DATA_ERROR");
    ROS_WARN_THROTTLE(2.0, "%s_DATA_ERROR: landmark data with error code %d: not published", kTag,
                      d.error);
    return;
  }
  nav_stack_msgs::ReflectorScan msg;
  const double back = latency_s_ + revolution_s_;
  msg.header.stamp = received.toSec() > back ? received - ros::Duration(back) : received;
  msg.header.frame_id = sensor_frame_id_;
  msg.scan_time = static_cast<float>(revolution_s_);
  for (const auto& f : d.reflectors) {
    if (!f.has_polar || f.dist_mm <= 0) {
      count("NAV350_NO_POLAR");  // a reflector without range and bearing is no use here
      continue;
    }
    const double bearing = std::fmod(
        static_cast<double>(f.phi_mdeg) * M_PI / 180000.0 + angle_offset_rad_ + 4.0 * M_PI,
        2.0 * M_PI);
    msg.range.push_back(static_cast<float>(static_cast<double>(f.dist_mm) / 1000.0));
    msg.bearing.push_back(static_cast<float>(bearing));
    msg.id.push_back(use_device_ids_ && f.has_optional ? static_cast<int32_t>(f.global_id) : -1);
  }
  reflectors_pub_.publish(msg);
  std::lock_guard<std::mutex> lock(mutex_);
  ++published_;
}

void Nav200DriverRos::cycleLandmark() {
  // wait = 1: the device answers when the head has completed its next revolution, so the
  // requests follow the head without a timer of our own.
  const auto reply = colaTransact(nav350::landmarkDataRequest(true, 0), reply_timeout_s_);
  const ros::Time received = ros::Time::now();
  if (!reply) {
    count("NAV350_TIMEOUT");
    if (++landmark_timeouts_ >= 5) {
      ROS_WARN("%s_TIMEOUT: 5 requests unanswered: reconnecting", kTag);
      port_.close();
      landmark_timeouts_ = 0;
    }
    return;
  }
  landmark_timeouts_ = 0;
  if (const auto d = nav350::decodeLandmarkData(*reply)) {
    handleLandmarks(*d, received);
  } else if (!nav350::decodeRefusal(*reply)) {
    count("NAV350_BAD_ANSWER");
    ROS_WARN_THROTTLE(2.0, "%s_BAD_ANSWER: a landmark answer that does not decode: skipped", kTag);
  }
}

void Nav200DriverRos::cyclePosition(int* timeouts) {
  const double cycle_start = wall();
  nav200::Telegram request = nav200::positionRequest();
  if (use_speed_) {
    std::lock_guard<std::mutex> lock(mutex_);
    request = nav200::positionWithSpeedRequest(v_mps_ * std::cos(heading_rad_),
                                               v_mps_ * std::sin(heading_rad_));
  }
  const auto reply = transact(request, reply_timeout_s_);
  const ros::Time received = ros::Time::now();
  if (!reply) {
    count("NAV200_TIMEOUT");
    if (++*timeouts >= 5) {
      ROS_WARN("%s_TIMEOUT: 5 requests unanswered: reconnecting", kTag);
      port_.close();
      *timeouts = 0;
    }
  } else if (const auto position = nav200::decodePosition(*reply)) {
    *timeouts = 0;
    handlePosition(*position, received);
  }
  const double rest = 1.0 / rate_hz_ - (wall() - cycle_start);
  if (rest > 0) std::this_thread::sleep_for(std::chrono::duration<double>(rest));
}

void Nav200DriverRos::updateParserCounts() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (landmark_) {
    counts_["NAV350_SKIPPED_BYTES"] = skipped_base_ + cola_parser_.skippedBytes();
    counts_["NAV350_DROPPED_TELEGRAMS"] = cola_dropped_base_ + cola_parser_.droppedTelegrams();
  } else {
    counts_["NAV200_BAD_BCC"] = bad_bcc_base_ + parser_.badChecksums();
    counts_["NAV200_SKIPPED_BYTES"] = skipped_base_ + parser_.skippedBytes();
  }
}

void Nav200DriverRos::run() {
  int timeouts = 0;
  while (running_) {
    if (!port_.isOpen()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        connected_ = false;
      }
      try {
        port_.open(port_path_, baud_);
        bad_bcc_base_ += parser_.badChecksums();
        skipped_base_ += parser_.skippedBytes() + cola_parser_.skippedBytes();
        cola_dropped_base_ += cola_parser_.droppedTelegrams();
        parser_ = nav200::Parser{};
        cola_parser_ = nav350::Parser{};
        if (!(landmark_ ? initialiseLandmark() : initialise())) {
          port_.close();
        } else {
          std::lock_guard<std::mutex> lock(mutex_);
          connected_ = true;
          ROS_INFO("%s: %s on %s", kTag, landmark_ ? "landmark mode" : "positioning",
                   port_path_.c_str());
        }
      } catch (const std::exception& e) {
        ROS_WARN_THROTTLE(10.0, "%s_PORT: %s; retrying every %.1f s", kTag, e.what(),
                          reconnect_period_s_);
      }
      if (!port_.isOpen()) {
        count(landmark_ ? "NAV350_RECONNECT" : "NAV200_RECONNECT");
        std::this_thread::sleep_for(std::chrono::duration<double>(reconnect_period_s_));
        continue;
      }
    }
    if (landmark_) {
      cycleLandmark();
    } else {
      cyclePosition(&timeouts);
    }
    updateParserCounts();
  }
}

void Nav200DriverRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  if (connected_) {
    status.summary(DiagnosticStatus::OK, landmark_ ? "landmark mode" : "positioning");
  } else {
    status.summary(DiagnosticStatus::ERROR, "NAV200_PORT: not connected");
  }
  status.add("port", port_path_);
  status.add("protocol", landmark_ ? "nav350_landmark" : "nav200");
  status.add(landmark_ ? "scans published" : "poses published", published_);
  for (const auto& [tag, n] : counts_) status.add(tag, n);
}

}  // namespace nav_drivers
