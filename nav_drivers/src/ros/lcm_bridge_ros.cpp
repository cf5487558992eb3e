#include "lcm_bridge_ros.h"

#include <nav_drivers/ros/conversions.h>

#include <nav_drivers/lcm_raw.h>
#include <nav_ros_util/ros/params.h>
#include <nav_world/world.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

namespace nav_drivers {
namespace {

constexpr char kTag[] = "BRIDGE";

}  // namespace

double LcmBridgeRos::wallNow() {
  using std::chrono::duration;
  using std::chrono::system_clock;
  return duration<double>(system_clock::now().time_since_epoch()).count();
}

LcmBridgeRos::LcmBridgeRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh), updater_(nh, private_nh) {
  nav_ros_util::ParamLoader p(private_nh, "BRIDGE_PARAM");
  // Robot geometry and limits: the world file's robot section, as for every other node.
  const std::string world_file = p.text("world_file", "");
  if (world_file.empty()) {
    throw nav_ros_util::ParamError("BRIDGE_PARAM: parameter world_file is required");
  }
  // The ultrasonic ring (count, cone, ranges) is the world's sensors.sonar.
  const nav_world::World world = nav_world::loadWorld(
      world_file, nav_world::kRobot | nav_world::kSensors, nav_world::kSensors);
  BridgeOptions o;
  o.odometry.wheel_radius_m = world.robot.wheel_radius_m;
  o.odometry.wheel_base_m = world.robot.wheel_base_m;
  o.odometry.encoder_ticks_per_rev = world.robot.encoder_ticks_per_rev;
  o.odometry.counter_bits = p.integer("counter_bits", 32, 16, 32);
  o.odometry.max_plausible_speed_mps =
      p.number("max_plausible_speed_mps", 3.0 * world.robot.max_wheel_speed_mps, 0.01, 100.0);
  o.control.max_speed_mps = world.robot.max_wheel_speed_mps;
  o.control.max_accel_mps2 = world.robot.max_wheel_accel_mps2;
  o.control.speed_at_full_duty_mps =
      p.number("speed_at_full_duty_mps", o.control.speed_at_full_duty_mps, 0.01, 100.0);
  o.control.dead_band = p.number("dead_band", o.control.dead_band, 0.0, 0.9);
  o.control.kp_per_mps = p.number("kp_per_mps", o.control.kp_per_mps, 0.0, 100.0);
  o.control.ki_per_m = p.number("ki_per_m", o.control.ki_per_m, 0.0, 1000.0);
  o.control.integral_limit = p.number("integral_limit", o.control.integral_limit, 0.0, 1.0);
  o.control.max_duty = p.number("max_duty", o.control.max_duty, 0.01, 1.0);
  o.command_timeout_s = p.number("command_timeout_s", o.command_timeout_s, 0.01, 10.0);
  o.encoder_timeout_s = p.number("encoder_timeout_s", o.encoder_timeout_s, 0.01, 10.0);
  o.status_timeout_s = p.number("status_timeout_s", o.status_timeout_s, 0.05, 60.0);
  o.max_packet_age_s = p.number("max_packet_age_s", o.max_packet_age_s, 0.0, 60.0);
  o.sonar_count = world.sonar.count;
  o.min_supply_voltage_v = p.number("min_supply_voltage_v", o.min_supply_voltage_v, 0.0, 100.0);
  const double rate_hz = p.number("control_rate_hz", 50.0, 1.0, 1000.0);
  control_period_s_ = 1.0 / rate_hz;
  const std::string url = p.text("lcm_url", "udpm://239.255.76.67:7667?ttl=0");
  channels_.motor_command = p.text("motor_command_channel", channels_.motor_command);
  channels_.encoders = p.text("encoders_channel", channels_.encoders);
  channels_.sonar = p.text("sonar_channel", channels_.sonar);
  channels_.status = p.text("status_channel", channels_.status);
  odom_frame_ = p.text("odom_frame", odom_frame_);
  base_frame_ = p.text("base_frame", base_frame_);
  publish_tf_ = p.boolean("publish_tf", true);
  const std::string hardware_id = p.text("hardware_id", "motor-microcontroller");
  // false: listen only (replaying an lcm-logger log through a file:// URL)
  const bool send_commands = p.boolean("send_commands", true);
  p.rejectUnknown();
  for (int i = 0; i < o.sonar_count; ++i) {
    sonar_frames_.push_back(nav_world::frames::sonar(i));
    sonar_fov_rad_.push_back(world.sonar.fov_rad);
    sonar_min_m_.push_back(world.sonar.min_range_m);
    sonar_max_m_.push_back(world.sonar.max_range_m);
  }
  bridge_ = std::make_unique<BaseBridge>(o);

  lcm_ = std::make_unique<lcm::LCM>(url);
  if (!lcm_->good()) throw std::runtime_error("BRIDGE_LCM: cannot open LCM URL '" + url + "'");
  // Raw subscriptions: the bridge decodes (and counts) every packet itself.
  for (const auto* channel : {&channels_.encoders, &channels_.sonar, &channels_.status}) {
    subscribeRaw<LcmBridgeRos, &LcmBridgeRos::onRawPacket>(*lcm_, *channel, this);
  }

  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 100);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 100);
  sonar_pub_ = nh_.advertise<sensor_msgs::Range>("sonar", 100);
  subs_.push_back(nh_.subscribe("wheel_cmd", 10, &LcmBridgeRos::onWheelCmd, this,
                                ros::TransportHints().tcpNoDelay()));
  subs_.push_back(nh_.subscribe("cmd_vel", 10, &LcmBridgeRos::onCmdVel, this,
                                ros::TransportHints().tcpNoDelay()));
  updater_.setHardwareID(hardware_id);
  updater_.add("LCM bridge", this, &LcmBridgeRos::diagnose);
  diag_timer_ = nh_.createTimer(ros::Duration(1.0),
                                [this](const ros::TimerEvent&) { updater_.force_update(); });
  if (send_commands) {
    control_timer_ = nh_.createWallTimer(ros::WallDuration(control_period_s_),
                                         &LcmBridgeRos::onControlTimer, this);
  }
  send_commands_ = send_commands;
  lcm_thread_ = std::thread([this] { lcmLoop(); });
  ROS_INFO("%s: %s, channels %s/%s/%s/%s, control %.0f Hz, command timeout %.2f s", kTag,
           url.c_str(), channels_.motor_command.c_str(), channels_.encoders.c_str(),
           channels_.sonar.c_str(), channels_.status.c_str(), rate_hz, o.command_timeout_s);
}

LcmBridgeRos::~LcmBridgeRos() {
  // Timers first: their callbacks use members (updater_, bridge_) destroyed before them.
  diag_timer_.stop();
  control_timer_.stop();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s_LATENCY: LCM receive -> ROS publish p50 %.0f us, p99 %.0f us (%ld packets); "
                  "/wheel_cmd -> LCM motor command p50 %.0f us, p99 %.0f us (%ld commands)",
                  kTag, lcm_to_ros_.percentile(0.5) * 1e6, lcm_to_ros_.percentile(0.99) * 1e6,
                  lcm_to_ros_.total(), command_to_lcm_.percentile(0.5) * 1e6,
                  command_to_lcm_.percentile(0.99) * 1e6, command_to_lcm_.total());
    // A manager shutting down (SIGINT) destroys its nodelets after ros::shutdown(), when
    // rosconsole prints nothing any more: the summary goes to stderr then.
    if (ros::isShuttingDown() || !ros::ok()) {
      std::fprintf(stderr, "%s\n", line);
    } else {
      ROS_INFO("%s", line);
    }
  }
  running_ = false;
  if (lcm_thread_.joinable()) lcm_thread_.join();
  // Last words to the microcontroller: brake now rather than after its watchdog period.
  if (lcm_ && send_commands_) {
    std::lock_guard<std::mutex> lock(mutex_);
    MotorCommand brake;
    brake.t_s = wallNow();
    brake.seq = bridge_->lastSentSeq() + 1;
    const auto msg = toLcm(brake);
    lcm_->publish(channels_.motor_command, &msg);
  }
}

void LcmBridgeRos::lcmLoop() {
  while (running_) {
    // 50 ms: the longest the destructor waits for this thread.
    if (lcm_->handleTimeout(50) < 0) {
      ROS_ERROR_THROTTLE(5.0, "%s_LCM: lcm handle failed; retrying", kTag);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
}

void LcmBridgeRos::logDrop(const std::string& channel, const std::string& tag) {
  ROS_WARN_THROTTLE(2.0, "%s: %s packet on %s dropped", tag.c_str(), channel.c_str(),
                    channel.c_str());
}

void LcmBridgeRos::onRawPacket(const lcm_recv_buf_t* rbuf, const char* channel_name) {
  const std::string channel(channel_name);
  const double now = wallNow();
  const ros::Time stamp = ros::Time::now();
  // The packet's arrival: when LCM received it (this handler may run later under load);
  // a log replayed (file://) gives the recorded receive times instead: then now.
  const double lcm_received = static_cast<double>(rbuf->recv_utime) * 1e-6;
  const double received = lcm_received <= now && lcm_received > now - 1.0 ? lcm_received : now;
  const double handling = now - received;
  const auto size = static_cast<size_t>(rbuf->data_size);
  std::lock_guard<std::mutex> lock(mutex_);
  PacketResult r;
  if (channel == channels_.encoders) {
    r = bridge_->onEncoderPacket(received, rbuf->data, size);
    if (r.accepted && bridge_->odometryUpdates() != last_published_updates_) {
      last_published_updates_ = bridge_->odometryUpdates();
      publishOdometry(sampled(stamp, handling + r.delay_s));
    }
  } else if (channel == channels_.sonar) {
    r = bridge_->onSonarPacket(received, rbuf->data, size);
    if (r.accepted) publishSonar(sampled(stamp, handling + r.delay_s));
  } else if (channel == channels_.status) {
    r = bridge_->onStatusPacket(received, rbuf->data, size);
  } else {
    return;
  }
  if (r.accepted && channel != channels_.status) {
    lcm_to_ros_.add(wallNow() - static_cast<double>(rbuf->recv_utime) * 1e-6);
  }
  if (!r.accepted) logDrop(channel, r.tag);
}

ros::Time LcmBridgeRos::sampled(const ros::Time& received, double delay_s) const {
  // The device's stamp in PC time is the reception minus the delivery delay its clock
  // estimate gives (on the ROS clock, which is simulated time in the simulator).
  const double back = std::clamp(
      delay_s, 0.0,
      bridge_->options().max_packet_age_s > 0.0 ? bridge_->options().max_packet_age_s : 1.0);
  return before(received, back);
}

void LcmBridgeRos::publishOdometry(const ros::Time& stamp) {
  const OdometryState& s = bridge_->odometry();
  joint_pub_.publish(toJointState(s, stamp));
  const nav_msgs::Odometry odom = toOdometry(s, stamp, odom_frame_, base_frame_);
  odom_pub_.publish(odom);
  if (publish_tf_) tf_.sendTransform(toTransform(odom));
}

void LcmBridgeRos::publishSonar(const ros::Time& stamp) {
  const SonarSweep& sweep = *bridge_->lastSonar();
  for (size_t i = 0; i < sweep.range_m.size(); ++i) {
    sonar_pub_.publish(toRange(sweep.range_m[i], stamp, sonar_frames_[i], sonar_fov_rad_[i],
                               sonar_min_m_[i], sonar_max_m_[i]));
  }
}

void LcmBridgeRos::onWheelCmd(const nav_stack_msgs::WheelSpeeds& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = wallNow();
  if (command_rx_t_ == 0.0) command_rx_t_ = now;
  if (!bridge_->setWheelSpeeds(now, msg.left, msg.right)) {
    ROS_WARN_THROTTLE(2.0,
                      "%s_BAD_COMMAND: non-finite /wheel_cmd dropped; the last good one "
                      "stays until command_timeout_s",
                      kTag);
  }
}

void LcmBridgeRos::onCmdVel(const geometry_msgs::Twist& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = wallNow();
  if (command_rx_t_ == 0.0) command_rx_t_ = now;
  if (!bridge_->setTwist(now, msg.linear.x, msg.angular.z)) {
    ROS_WARN_THROTTLE(2.0,
                      "%s_BAD_COMMAND: non-finite /cmd_vel dropped; the last good one "
                      "stays until command_timeout_s",
                      kTag);
  }
}

void LcmBridgeRos::onControlTimer(const ros::WallTimerEvent& /*e*/) {
  nav_lcm::motor_command_t msg;
  double command_rx_t = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double now = wallNow();
    const double dt = last_control_t_ > 0.0 ? now - last_control_t_ : control_period_s_;
    last_control_t_ = now;
    msg = toLcm(bridge_->control(now, std::min(dt, 4.0 * control_period_s_)));
    command_rx_t = std::exchange(command_rx_t_, 0.0);
  }
  if (lcm_->publish(channels_.motor_command, &msg) != 0) {
    ROS_ERROR_THROTTLE(2.0, "%s_LCM_SEND: motor command not sent", kTag);
    return;
  }
  if (command_rx_t > 0.0) {
    const double sent = wallNow();
    std::lock_guard<std::mutex> lock(mutex_);
    command_to_lcm_.add(sent - command_rx_t);
  }
}

void LcmBridgeRos::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  std::lock_guard<std::mutex> lock(mutex_);
  const double now = wallNow();
  status.summary(DiagnosticStatus::OK, "microcontroller link up");
  status.add("packets accepted", bridge_->packetsAccepted());
  // With BRIDGE_SEQ_GAP_ENCODERS: the link's encoder loss as the bridge sees it.
  status.add("encoder packets accepted", bridge_->odometryUpdates());
  status.add("LCM -> ROS latency p50 (us)", lcm_to_ros_.percentile(0.5) * 1e6);
  status.add("LCM -> ROS latency p99 (us)", lcm_to_ros_.percentile(0.99) * 1e6);
  status.add("wheel_cmd -> LCM latency p50 (us)", command_to_lcm_.percentile(0.5) * 1e6);
  status.add("wheel_cmd -> LCM latency p99 (us)", command_to_lcm_.percentile(0.99) * 1e6);
  status.add("last motor command seq", bridge_->lastSentSeq());
  for (const auto& [name, clock] :
       {std::pair<const char*, const DeviceClock*>{"microcontroller", &bridge_->mcuClock()},
        {"ultrasonic board", &bridge_->sonarClock()}}) {
    const std::string prefix = std::string(name) + " clock ";
    status.add(prefix + "offset (s)", clock->offsetS());
    status.add(prefix + "drift (ppm)", clock->driftPpm());
    status.add(prefix + "resets", clock->resets());
  }
  for (const auto& [tag, count] : bridge_->drops()) status.add(tag, count);
  const auto& st = bridge_->lastStatus();
  if (st) {
    status.add("microcontroller last seq", st->last_seq);
    status.add("commands in flight", bridge_->lastSentSeq() - st->last_seq);
    status.add("supply voltage (V)", st->supply_voltage_v);
    status.add("fault flags", st->fault_flags);
    status.add("commands rejected by microcontroller", st->commands_rejected);
  }
  if (bridge_->commandTimedOut(now)) {
    status.mergeSummary(DiagnosticStatus::OK, "no wheel command: motors braked");
  }
  if (st && st->supply_voltage_v < bridge_->options().min_supply_voltage_v) {
    status.mergeSummary(DiagnosticStatus::WARN, "BRIDGE_LOW_VOLTAGE: supply voltage low");
  }
  if (st && st->fault_flags != 0) {
    std::ostringstream f;
    f << "BRIDGE_MCU_FAULT:" << describeFaults(st->fault_flags);
    status.mergeSummary(DiagnosticStatus::ERROR, f.str());
  }
  if (st && st->watchdog_tripped && !bridge_->commandTimedOut(now)) {
    status.mergeSummary(DiagnosticStatus::ERROR,
                        "BRIDGE_MCU_WATCHDOG: microcontroller watchdog tripped while commanding");
  }
  if (bridge_->encodersStale(now)) {
    status.mergeSummary(DiagnosticStatus::ERROR,
                        "BRIDGE_NO_ENCODERS: no valid encoder packet, "
                        "motors braked");
  }
  if (bridge_->statusStale(now)) {
    status.mergeSummary(DiagnosticStatus::ERROR, "BRIDGE_NO_STATUS: no microcontroller status");
  }
}

}  // namespace nav_drivers
