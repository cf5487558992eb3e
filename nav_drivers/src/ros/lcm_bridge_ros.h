// LcmBridgeNodelet's wrapper: ROS <-> LCM for the motor/PWM microcontroller and the
// ultrasonic board. All logic is in nav_drivers::BaseBridge; this moves bytes and messages.
//
// Threads: an LCM thread of its own (lcm handle loop) delivers packets; the manager's
// worker threads deliver /wheel_cmd and /cmd_vel; a wall timer runs the control loop at
// control_rate_hz. `mutex_` guards `bridge_` and everything read from it.
#pragma once

#include <nav_drivers/base_bridge.h>
#include <nav_drivers/latency_stats.h>
#include <nav_ros_util/ros/diagnostics.h>
#include <nav_world/common.h>

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace nav_drivers {

class LcmBridgeRos {
 public:
  LcmBridgeRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~LcmBridgeRos();
  LcmBridgeRos(const LcmBridgeRos&) = delete;
  LcmBridgeRos& operator=(const LcmBridgeRos&) = delete;

 private:
  void onWheelCmd(const nav_stack_msgs::WheelSpeeds& msg);
  void onCmdVel(const geometry_msgs::Twist& msg);
  void onControlTimer(const ros::WallTimerEvent& e);
  void lcmLoop();
  void onRawPacket(const lcm_recv_buf_t* rbuf, const char* channel_name);
  /// When a packet received at `received` was stamped (mutex_ held).
  ros::Time sampled(const ros::Time& received, double delay_s) const;
  void publishOdometry(const ros::Time& stamp);  ///< mutex_ held
  void publishSonar(const ros::Time& stamp);     ///< mutex_ held
  void logDrop(const std::string& channel, const std::string& tag);
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  static double wallNow();

  ros::NodeHandle nh_;
  std::unique_ptr<lcm::LCM> lcm_;
  Channels channels_;
  std::string odom_frame_ = nav_world::frames::kOdom, base_frame_ = nav_world::frames::kBaseLink;
  bool publish_tf_ = true;
  bool send_commands_ = true;
  double control_period_s_ = 0.02;
  std::vector<double> sonar_fov_rad_, sonar_min_m_, sonar_max_m_;
  std::vector<std::string> sonar_frames_;

  std::mutex mutex_;  ///< guards bridge_, last_published_updates_, last_control_t_
  std::unique_ptr<BaseBridge> bridge_;
  long last_published_updates_ = 0;
  double last_control_t_ = 0.0;
  double command_rx_t_ = 0.0;    ///< wall time of the last /wheel_cmd or /cmd_vel, 0: sent
  LatencyStats lcm_to_ros_;      ///< LCM receive (LCM's recv_utime) -> ROS publish done
  LatencyStats command_to_lcm_;  ///< /wheel_cmd receipt -> motor command on LCM

  ros::Publisher joint_pub_, odom_pub_, sonar_pub_;
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer control_timer_;
  ros::Timer diag_timer_;
  tf2_ros::TransformBroadcaster tf_;
  nav_ros_util::DiagnosticUpdater updater_;
  std::atomic<bool> running_{true};
  std::thread lcm_thread_;
};

}  // namespace nav_drivers
