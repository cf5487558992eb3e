// Lms291DriverNodelet's wrapper: the SICK LMS291 on a serial port. On every (re)connection:
// at connect_baud (the sensor's power-on 9600) ask for `baud`, switch the port when the
// sensor acknowledges, then start continuous output (0x20 0x24); every 0xB0 scan becomes
// /scan (sensor_msgs/LaserScan in laser_link, REP 117: +inf where the sensor reports no
// return), stamped at the end of the scan minus half the scan time. No scan for
// data_timeout_s: the sensor is set up again; a vanished port is reopened.
//
// Threads: the device thread owns the port; `mutex_` guards what diagnostics read.
#pragma once

#include <nav_drivers/lms2xx_protocol.h>
#include <nav_drivers/serial_port.h>
#include <nav_ros_util/ros/diagnostics.h>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace nav_drivers {

class Lms291DriverRos {
 public:
  Lms291DriverRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~Lms291DriverRos();
  Lms291DriverRos(const Lms291DriverRos&) = delete;
  Lms291DriverRos& operator=(const Lms291DriverRos&) = delete;

 private:
  void run();
  bool setUp();
  bool changeMode(uint8_t mode);  ///< sends 0x20 mode, waits for the 0xA0 reply
  void publish(const lms2xx::Scan& scan, double received_wall, size_t telegram_bytes);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);

  std::string port_path_, frame_id_;
  int baud_ = 38400, connect_baud_ = 9600;
  double reply_timeout_s_ = 1.0, data_timeout_s_ = 1.0, reconnect_period_s_ = 1.0;
  double scan_time_s_ = 1.0 / 75.0, range_max_m_ = 8.0;
  SerialPort port_;
  lms2xx::Parser parser_;
  ros::Publisher scan_pub_;
  nav_ros_util::DiagnosticUpdater updater_;
  ros::Timer diag_timer_;
  std::mutex mutex_;  ///< guards counts_, streaming_, scans_
  std::map<std::string, long> counts_;
  bool streaming_ = false;
  long scans_ = 0;
  long bad_crc_base_ = 0, skipped_base_ = 0;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace nav_drivers
