// Nav200DriverNodelet's wrapper: a SICK laser navigator on a serial port, one of two
// sessions (nav_drivers/nav200_session.h, nav350_session.h; the device logic is there):
//
// protocol nav200 (positioning mode): the reflector table from the world file; position
// requests at rate_hz with the speed from /odom; each fix published as /nav200/pose
// (nav200_link in map), stamped on receipt minus latency_s, its covariance from the
// fix's sigmas.
//
// protocol nav350_landmark (a NAV350-class device in landmark mode): one scan per head
// revolution, published as /nav200/reflectors (ReflectorScan in sensor_frame_id),
// stamped at the start of that revolution (receipt minus latency_s minus revolution_s).
//
// The port is reopened every reconnect_period_s while the session is not connected.
// The session's counters are /diagnostics; its warnings the log (per tag at most one
// every 2 s; port errors one every 10 s).
//
// Threads: the device thread owns the session; /odom arrives on the manager's threads.
// `mutex_` guards the speed and what the diagnostics read.
#pragma once

#include <nav_drivers/nav200_session.h>
#include <nav_drivers/nav350_session.h>
#include <nav_drivers/serial_port.h>
#include <nav_ros_util/ros/diagnostics.h>

#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace nav_drivers {

class Nav200DriverRos {
 public:
  Nav200DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~Nav200DriverRos();
  Nav200DriverRos(const Nav200DriverRos&) = delete;
  Nav200DriverRos& operator=(const Nav200DriverRos&) = delete;

 private:
  void run();
  void cyclePosition();
  void cycleLandmark();
  /// Sleeps `s` seconds, or less when the nodelet is unloaded.
  void pause(double s) const;
  void log(const std::string& tag, const std::string& text);
  void onOdom(const nav_msgs::Odometry& msg);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  DeviceSession& session() const;

  bool landmark_ = false;  ///< protocol nav350_landmark
  std::string frame_id_, sensor_frame_id_;
  double rate_hz_ = 8.0, latency_s_ = 0.0, revolution_s_ = 0.125, reconnect_period_s_ = 1.0;

  std::unique_ptr<SerialLink> port_;
  std::unique_ptr<Nav200Session> nav200_;
  std::unique_ptr<Nav350Session> nav350_;
  std::map<std::string, double> last_warning_s_;  ///< by tag; the device thread's

  ros::Publisher pose_pub_;
  ros::Publisher reflectors_pub_;
  ros::Subscriber odom_sub_;
  nav_ros_util::DiagnosticUpdater updater_;
  ros::Timer diag_timer_;

  std::mutex mutex_;  ///< guards speed_mps_, counts_, connected_, published_
  double speed_mps_ = 0.0;
  std::map<std::string, long> counts_;
  bool connected_ = false;
  long published_ = 0;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace nav_drivers
