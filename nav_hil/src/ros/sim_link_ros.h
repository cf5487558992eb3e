// SimLinkNodelet's wrapper (hardware-in-the-loop only): couples nav_sim's world to the
// microcontroller emulator over LCM. The emulator's true rim speeds (NAV_SIM_WHEELS) drive
// the simulated robot (sim/wheel_truth, which nav_sim takes as exact wheel speeds, stamped
// with the emulator's wall clock at the measurement); the
// ultrasonic ranges nav_sim measures in its world (sim/sonar, one Range per transducer)
// go to the emulated ultrasonic board as one sweep (NAV_SIM_SONAR). Where nav_sim has the
// robot (ground_truth) goes to the SICK emulators (NAV_SIM_TRUTH, nav_hil_lcm::sim_truth_t;
// sick_emulator --truth-lcm), which then answer from there: the closed loop of
// robot_emulated.launch.
//
// Threads: the LCM thread publishes sim/wheel_truth; the manager's threads deliver
// sim/sonar and ground_truth. `mutex_` guards the sweep being gathered.
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace nav_hil {

class SimLinkRos {
 public:
  SimLinkRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~SimLinkRos();
  SimLinkRos(const SimLinkRos&) = delete;
  SimLinkRos& operator=(const SimLinkRos&) = delete;

 private:
  void onSonar(const sensor_msgs::Range& msg);
  void onTruth(const nav_msgs::Odometry& msg);
  void onRawWheels(const lcm_recv_buf_t* rbuf, const char* channel);

  ros::NodeHandle nh_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::string wheels_channel_, sonar_channel_, truth_channel_;
  int sonar_count_ = 0;  ///< the world's sensors.sonar.count
  ros::Publisher wheel_pub_;
  ros::Subscriber sonar_sub_, truth_sub_;
  std::mutex mutex_;  ///< guards sweep_, seen_, sweep_seq_
  std::vector<double> sweep_;
  std::vector<bool> seen_;
  int32_t sweep_seq_ = 0;
  long bad_ = 0;
  std::atomic<bool> running_{true};
  std::thread lcm_thread_;
};

}  // namespace nav_hil
