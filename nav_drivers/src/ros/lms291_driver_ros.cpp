#include "lms291_driver_ros.h"

#include <nav_drivers/ros/conversions.h>
#include <nav_ros_util/ros/params.h>
#include <nav_world/common.h>
#include <sensor_msgs/LaserScan.h>

#include <chrono>
#include <cmath>

namespace nav_drivers {
namespace {

constexpr char kTag[] = "LMS291";
using nav_world::kPi;

double wall() { return ros::WallTime::now().toSec(); }

}  // namespace

Lms291DriverRos::Lms291DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : updater_(nh, private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "LMS291_PARAM");
  port_path_ = p.text("port", "/dev/ttyS1");
  baud_ = p.integer("baud", 38400, 9600, 500000);
  connect_baud_ = p.integer("connect_baud", 9600, 9600, 500000);
  if (!lms2xx::baudModeByte(baud_)) {
    throw nav_ros_util::ParamError("LMS291_PARAM: baud must be 9600, 19200, 38400 or 500000");
  }
  reply_timeout_s_ = p.number("reply_timeout_s", 1.0, 0.05, 10.0);
  data_timeout_s_ = p.number("data_timeout_s", 1.0, 0.05, 60.0);
  reconnect_period_s_ = p.number("reconnect_period_s", 1.0, 0.05, 60.0);
  scan_time_s_ = p.number("scan_time_s", 1.0 / 75.0, 0.001, 1.0);
  range_max_m_ = p.number("range_max_m", 8.0, 0.1, 100.0);
  frame_id_ = p.text("frame_id", nav_world::frames::kLaser);
  p.rejectUnknown();
  ros::NodeHandle n(nh);
  scan_pub_ = n.advertise<sensor_msgs::LaserScan>("scan", 20);
  updater_.setHardwareID("SICK LMS291 on " + port_path_);
  updater_.add("LMS291", this, &Lms291DriverRos::diagnose);
  diag_timer_ = n.createTimer(ros::Duration(1.0),
                              [this](const ros::TimerEvent&) { updater_.force_update(); });
  thread_ = std::thread([this] { run(); });
  ROS_INFO("%s: %s, %d baud (connecting at %d)", kTag, port_path_.c_str(), baud_, connect_baud_);
}

Lms291DriverRos::~Lms291DriverRos() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

bool Lms291DriverRos::changeMode(uint8_t mode) {
  if (!port_.write(lms2xx::encode(lms2xx::changeModeRequest(mode)))) return false;
  const double deadline = wall() + reply_timeout_s_;
  while (running_ && port_.isOpen() && wall() < deadline) {
    const auto bytes = port_.read(512, 20);
    for (const auto& t : parser_.feed(bytes.data(), bytes.size())) {
      if (t.command == lms2xx::kReplyChangeMode) return !t.data.empty() && t.data[0] == 0x00;
    }
  }
  return false;
}

bool Lms291DriverRos::setUp() {
  // (1) Baud switch at connect_baud; a sensor already at `baud` (the driver restarted)
  // does not answer there, so try `baud` directly too. (2) Continuous output.
  const uint8_t baud_mode = *lms2xx::baudModeByte(baud_);
  bool at_baud = false;
  if (connect_baud_ != baud_) {
    port_.setBaud(connect_baud_);
    if (changeMode(baud_mode)) {
      port_.setBaud(baud_);
      at_baud = true;
    } else {
      port_.setBaud(baud_);
    }
  }
  if (!at_baud && !changeMode(baud_mode)) {
    ROS_WARN("%s_INIT: no answer to the baud change at %d or %d baud", kTag, connect_baud_, baud_);
    return false;
  }
  if (!changeMode(lms2xx::kModeContinuous)) {
    ROS_WARN("%s_INIT: continuous output not acknowledged", kTag);
    return false;
  }
  return true;
}

void Lms291DriverRos::publish(const lms2xx::Scan& scan, double received_wall,
                              size_t telegram_bytes) {
  sensor_msgs::LaserScan msg;
  // End of the scan: its last byte arrived now, the whole telegram took bytes * 10 / baud
  // on the line after the scan ended; the stamp is half a scan before that end.
  const double line_s = static_cast<double>(telegram_bytes) * 10.0 / baud_;
  const double age_s = wall() - received_wall + line_s + 0.5 * scan_time_s_;
  msg.header.stamp = before(ros::Time::now(), age_s);
  msg.header.frame_id = frame_id_;
  const size_t n = scan.range_m.size();
  msg.angle_min = static_cast<float>(-kPi / 2);
  msg.angle_max = static_cast<float>(kPi / 2);
  msg.angle_increment = n > 1 ? static_cast<float>(kPi / static_cast<double>(n - 1)) : 0.0f;
  // The mirror turns a full revolution per scan; the beams cover half of it.
  msg.scan_time = static_cast<float>(scan_time_s_);
  msg.time_increment = static_cast<float>(scan_time_s_ * msg.angle_increment / (2.0 * kPi));
  msg.range_min = 0.0f;
  msg.range_max = static_cast<float>(range_max_m_);
  msg.ranges.reserve(n);
  for (const double r : scan.range_m) msg.ranges.push_back(static_cast<float>(r));
  scan_pub_.publish(msg);
}

void Lms291DriverRos::run() {
  double last_scan = 0.0;
  while (running_) {
    if (!port_.isOpen() || last_scan < 0.0) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        streaming_ = false;
      }
      try {
        if (!port_.isOpen()) port_.open(port_path_, connect_baud_);
        bad_crc_base_ += parser_.badChecksums();
        skipped_base_ += parser_.skippedBytes();
        parser_ = lms2xx::Parser{};
        if (setUp()) {
          std::lock_guard<std::mutex> lock(mutex_);
          streaming_ = true;
          last_scan = wall();
          ROS_INFO("%s: streaming at %d baud", kTag, baud_);
        } else {
          port_.close();
        }
      } catch (const std::exception& e) {
        ROS_WARN_THROTTLE(10.0, "%s_PORT: %s; retrying every %.1f s", kTag, e.what(),
                          reconnect_period_s_);
        port_.close();
      }
      if (!port_.isOpen()) {
        std::lock_guard<std::mutex> lock(mutex_);
        ++counts_["LMS291_RECONNECT"];
      }
      if (!port_.isOpen()) {
        std::this_thread::sleep_for(std::chrono::duration<double>(reconnect_period_s_));
        continue;
      }
    }
    const auto bytes = port_.read(1024, 20);
    const double received = wall();
    for (const auto& t : parser_.feed(bytes.data(), bytes.size())) {
      if (t.command != lms2xx::kReplyScan) continue;
      const auto scan = lms2xx::decodeScan(t);
      std::lock_guard<std::mutex> lock(mutex_);
      if (!scan) {
        ++counts_["LMS291_BAD_SCAN"];
        continue;
      }
      publish(*scan, received, 6 + 1 + t.data.size());
      ++scans_;
      last_scan = received;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      counts_["LMS291_BAD_CRC"] = bad_crc_base_ + parser_.badChecksums();
      counts_["LMS291_SKIPPED_BYTES"] = skipped_base_ + parser_.skippedBytes();
    }
    if (received - last_scan > data_timeout_s_) {
      ROS_WARN("%s_NO_DATA: no scan for %.1f s: setting the sensor up again", kTag,
               data_timeout_s_);
      std::lock_guard<std::mutex> lock(mutex_);
      ++counts_["LMS291_DATA_TIMEOUT"];
      last_scan = -1.0;  // set up again on the next turn
    }
  }
}

void Lms291DriverRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  if (streaming_) {
    status.summary(DiagnosticStatus::OK, "streaming");
  } else {
    status.summary(DiagnosticStatus::ERROR, "LMS291_PORT: not streaming");
  }
  status.add("port", port_path_);
  status.add("scans", scans_);
  for (const auto& [tag, n] : counts_) status.add(tag, n);
}

}  // namespace nav_drivers
