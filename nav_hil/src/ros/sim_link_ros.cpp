#include "sim_link_ros.h"

#include <nav_drivers/lcm_packets.h>
#include <nav_drivers/lcm_raw.h>
#include <nav_ros_util/ros/params.h>
#include <nav_ros_util/ros/yaw.h>
#include <nav_stack_msgs/WheelSpeeds.h>
#include <nav_world/common.h>
#include <nav_world/world.h>
#include <nav_hil_lcm/sim_truth_t.hpp>

#include <chrono>
#include <cmath>

namespace nav_hil {
namespace {

using nav_drivers::Channels;
using nav_drivers::decodeSimWheels;
using nav_drivers::PacketError;
using nav_drivers::SimWheels;
using nav_drivers::SonarSweep;
using nav_drivers::subscribeRaw;
using nav_drivers::tag;
using nav_drivers::toLcm;

constexpr char kTag[] = "SIMLINK";

using nav_world::frames::sonarIndex;

}  // namespace

SimLinkRos::SimLinkRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh) : nh_(nh) {
  nav_ros_util::ParamLoader p(private_nh, "SIMLINK_PARAM");
  const std::string url = p.text("lcm_url", "udpm://239.255.76.67:7667?ttl=0");
  wheels_channel_ = p.text("sim_wheels_channel", Channels{}.sim_wheels);
  sonar_channel_ = p.text("sim_sonar_channel", Channels{}.sim_sonar);
  truth_channel_ = p.text("sim_truth_channel", "NAV_SIM_TRUTH");
  const std::string world_file = p.text("world_file", "");
  if (world_file.empty()) {
    throw nav_ros_util::ParamError("SIMLINK_PARAM: parameter world_file is required");
  }
  // The ring's size is the world's sensors.sonar, as for the simulator and the bridge.
  sonar_count_ =
      nav_world::loadWorld(world_file, nav_world::kSensors, nav_world::kSensors).sonar.count;
  p.rejectUnknown();
  sweep_.assign(static_cast<size_t>(sonar_count_), std::numeric_limits<double>::infinity());
  seen_.assign(static_cast<size_t>(sonar_count_), false);
  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) throw std::runtime_error("SIMLINK_LCM: cannot open LCM URL '" + url + "'");
  subscribeRaw<SimLinkRos, &SimLinkRos::onRawWheels>(*lcm_, wheels_channel_, this);
  wheel_pub_ = nh_.advertise<nav_stack_msgs::WheelSpeeds>("sim/wheel_truth", 100);
  sonar_sub_ = nh_.subscribe("sim/sonar", 100, &SimLinkRos::onSonar, this);
  truth_sub_ = nh_.subscribe("ground_truth", 100, &SimLinkRos::onTruth, this);
  lcm_thread_ = std::thread([this] {
    while (running_) lcm_->handleTimeout(50);
  });
  ROS_INFO("%s: %s <-> sim/wheel_truth, sim/sonar -> %s, ground_truth -> %s", kTag,
           wheels_channel_.c_str(), sonar_channel_.c_str(), truth_channel_.c_str());
}

SimLinkRos::~SimLinkRos() {
  running_ = false;
  if (lcm_thread_.joinable()) lcm_thread_.join();
}

void SimLinkRos::onRawWheels(const lcm_recv_buf_t* rbuf, const char* /*channel*/) {
  const auto decoded = decodeSimWheels(rbuf->data, static_cast<size_t>(rbuf->data_size));
  if (const auto* e = std::get_if<PacketError>(&decoded)) {
    ROS_WARN_THROTTLE(2.0, "%s: %s packet on %s dropped", tag(*e), kTag, wheels_channel_.c_str());
    return;
  }
  const auto& w = std::get<SimWheels>(decoded);
  nav_stack_msgs::WheelSpeeds msg;
  // The emulator's wall clock at the measurement (not ROS time): the simulator runs the
  // speeds at their wall times (nav_sim's hardware_in_the_loop), also when its clock
  // catches up after a stall, where ROS time would have stood still.
  msg.header.stamp.fromSec(w.t_s);
  msg.left = w.left_mps;
  msg.right = w.right_mps;
  wheel_pub_.publish(msg);
}

void SimLinkRos::onTruth(const nav_msgs::Odometry& msg) {
  nav_hil_lcm::sim_truth_t m;
  m.utime = static_cast<int64_t>(std::llround(msg.header.stamp.toSec() * 1e6));
  m.x_m = msg.pose.pose.position.x;
  m.y_m = msg.pose.pose.position.y;
  m.yaw_rad = nav_ros_util::yawOf(msg.pose.pose.orientation);
  m.v_mps = msg.twist.twist.linear.x;
  m.omega_radps = msg.twist.twist.angular.z;
  lcm_->publish(truth_channel_, &m);
}

void SimLinkRos::onSonar(const sensor_msgs::Range& msg) {
  const int i = sonarIndex(msg.header.frame_id);
  std::lock_guard<std::mutex> lock(mutex_);
  if (i < 0 || i >= sonar_count_ || std::isnan(msg.range)) {
    if (++bad_ % 100 == 1) {
      ROS_WARN("%s_BAD_SONAR: reading from '%s' ignored", kTag, msg.header.frame_id.c_str());
    }
    return;
  }
  sweep_[static_cast<size_t>(i)] = msg.range;
  seen_[static_cast<size_t>(i)] = true;
  // The simulator sends a whole ring at one instant: the last transducer closes the sweep.
  if (i != sonar_count_ - 1) return;
  SonarSweep s;
  s.t_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  s.seq = sweep_seq_++;
  s.range_m = sweep_;
  const auto packet = toLcm(s);
  lcm_->publish(sonar_channel_, &packet);
  seen_.assign(seen_.size(), false);
}

}  // namespace nav_hil
