// Nav200DriverNodelet's wrapper: the SICK NAV200 on a serial port in positioning mode.
// On every (re)connection: standby, the reflector table downloaded from the world file,
// positioning mode; then position requests at rate_hz (Pv with the speed from /odom, or
// PP), each reply published as /nav200/pose (nav200_link in map), stamped on receipt
// minus latency_s, with a covariance that grows as the quality falls. Low quality and
// the invalid flags are reported, not published. The port is reopened when it vanishes.
//
// Threads: the device thread owns the port; /odom arrives on the manager's threads.
// `mutex_` guards the speed and the counters the diagnostics read.
#pragma once

#include <nav_drivers/nav200_protocol.h>
#include <nav_drivers/serial_port.h>

#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace nav_drivers {

class Nav200DriverRos {
 public:
  Nav200DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~Nav200DriverRos();
  Nav200DriverRos(const Nav200DriverRos&) = delete;
  Nav200DriverRos& operator=(const Nav200DriverRos&) = delete;

 private:
  struct Reflector {
    uint8_t number;
    double x_m, y_m;
  };
  void run();
  bool initialise();
  /// Sends `request` and waits for the reply of the same mode (or an error telegram).
  std::optional<nav200::Telegram> transact(const nav200::Telegram& request, double timeout_s);
  void handlePosition(const nav200::Position& p, const ros::Time& received);
  void count(const std::string& tag);
  void onOdom(const nav_msgs::Odometry& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string port_path_, frame_id_;
  int baud_ = 19200;
  double rate_hz_ = 8.0, latency_s_ = 0.0, reply_timeout_s_ = 0.5, reconnect_period_s_ = 1.0;
  double pose_sigma_m_ = 0.005, pose_sigma_rad_ = 0.002;
  int min_quality_ = 30;
  bool use_speed_ = true;
  std::vector<Reflector> reflectors_;

  SerialPort port_;
  nav200::Parser parser_;
  ros::Publisher pose_pub_;
  ros::Subscriber odom_sub_;
  diagnostic_updater::Updater updater_;
  ros::Timer diag_timer_;

  std::mutex mutex_;  ///< guards v_mps_, omega_radps_, heading_rad_, counts_, connected_
  double v_mps_ = 0.0, heading_rad_ = 0.0;
  std::map<std::string, long> counts_;
  bool connected_ = false;
  long published_ = 0;
  long bad_bcc_base_ = 0, skipped_base_ = 0;  ///< the parsers' counts before a reconnect
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace nav_drivers
