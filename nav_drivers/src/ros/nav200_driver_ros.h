// Nav200DriverNodelet's wrapper: the SICK laser navigator on a serial port, one of two
// protocols behind the same interface (port, reconnection, diagnostics):
//
// protocol nav200 (positioning mode): on every (re)connection standby, the reflector
// table downloaded from the world file, positioning mode; then position requests at
// rate_hz (Pv with the speed from /odom, or PP), each reply published as /nav200/pose
// (nav200_link in map), stamped on receipt minus latency_s, with a covariance that grows
// as the quality falls. Low quality and the invalid flags are reported, not published.
//
// protocol nav350_landmark (a NAV350-class device in landmark mode, CoLa-A): on every
// (re)connection the landmark state; then one landmark request per head revolution
// (wait for the next), each answer published as /nav200/reflectors (ReflectorScan:
// range and bearing of each reflector in sensor_frame_id), stamped at the start of that
// revolution (receipt minus latency_s minus revolution_s). Refusals (sFA) and answers
// with an error code are reported, not published.
//
// The port is reopened when it vanishes.
//
// Threads: the device thread owns the port; /odom arrives on the manager's threads.
// `mutex_` guards the speed and the counters the diagnostics read.
#pragma once

#include <nav_drivers/nav200_protocol.h>
#include <nav_drivers/nav350_protocol.h>
#include <nav_drivers/serial_port.h>
#include <nav_world/common.h>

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
  // nav350_landmark
  bool initialiseLandmark();
  /// Sends `request` and waits for the sAN answer of its method (or an sFA refusal).
  std::optional<nav350::Tokens> colaTransact(const nav350::Tokens& request, double timeout_s);
  void cycleLandmark();
  void handleLandmarks(const nav350::LandmarkData& d, const ros::Time& received);
  void cyclePosition(int* timeouts);
  void updateParserCounts();
  void count(const std::string& tag);
  void onOdom(const nav_msgs::Odometry& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string port_path_, frame_id_;
  int baud_ = 19200;
  double rate_hz_ = 8.0, latency_s_ = 0.0, reply_timeout_s_ = 0.5, reconnect_period_s_ = 1.0;
  double pose_sigma_m_ = 0.005, pose_sigma_rad_ = 0.002;
  int min_quality_ = 30;
  bool use_speed_ = true;
  bool landmark_ = false;  ///< protocol nav350_landmark
  std::string sensor_frame_id_ = nav_world::frames::kNav200;
  double revolution_s_ = 0.125, angle_offset_rad_ = 0.0;
  bool use_device_ids_ = false;
  int landmark_timeouts_ = 0;
  std::vector<Reflector> reflectors_;

  SerialPort port_;
  nav200::Parser parser_;
  nav350::Parser cola_parser_;
  ros::Publisher pose_pub_;
  ros::Publisher reflectors_pub_;
  ros::Subscriber odom_sub_;
  diagnostic_updater::Updater updater_;
  ros::Timer diag_timer_;

  std::mutex mutex_;  ///< guards v_mps_, omega_radps_, heading_rad_, counts_, connected_
  double v_mps_ = 0.0, heading_rad_ = 0.0;
  std::map<std::string, long> counts_;
  bool connected_ = false;
  long published_ = 0;
  long bad_bcc_base_ = 0, skipped_base_ = 0;  ///< the parsers' counts before a reconnect
  long cola_dropped_base_ = 0;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace nav_drivers
