// The PC side of the microcontroller link (ROS-free): wheel speed commands in, PWM
// motor commands out, encoder packets to odometry, sonar and status packets checked and
// counted. The ROS wrapper (src/ros/lcm_bridge_ros.*) only moves bytes and messages.
//
// Safety, in this order:
//  - a wheel command older than command_timeout_s: target 0 and the motors braked
//    (enable = false), as diff_drive_controller does; the microcontroller's own watchdog
//    brakes them too if even that command does not arrive;
//  - no valid encoder sample for encoder_timeout_s: braked (the speed loop is blind);
//  - a packet that fails any check is dropped and counted under its tag; it never
//    changes a motor command.
//
// Time: every t_s argument is the PC's wall clock in seconds. Packets carry their
// device's utime, from a clock of its own (counting from its boot, drifting): a
// DeviceClock per device (the microcontroller: encoders and status; the ultrasonic
// board: sonar) relates it to the PC's from the packets' arrival, and a packet is stale
// when its delivery delay, so estimated, is over max_packet_age_s.
#pragma once

#include "nav_drivers/device_clock.h"
#include "nav_drivers/encoder_odometry.h"
#include "nav_drivers/lcm_packets.h"
#include "nav_drivers/wheel_controller.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace nav_drivers {

struct BridgeOptions {
  OdometryOptions odometry;
  WheelControlOptions control;
  double command_timeout_s = 0.25;  ///< PC-side: brake when the last wheel command is older
  double encoder_timeout_s = 0.1;   ///< brake when the last valid encoder sample is older
  double status_timeout_s = 1.0;    ///< diagnostics error when no status for this long
  /// Packets delivered later than this after their device stamp (in PC time, through the
  /// device's clock estimate) are stale. 0 disables the check (replaying a log).
  double max_packet_age_s = 0.5;
  /// The device clock estimate's bins and window (its late_s is max_packet_age_s).
  DeviceClockOptions clock;
  int sonar_count = 12;
  double min_supply_voltage_v = 20.0;  ///< diagnostics warning below
  void validate() const;               ///< throws std::invalid_argument naming the field
};

/// Counters of dropped or suspicious input, by stable tag (e.g. "LCM_SHORT",
/// "BRIDGE_STALE", "BRIDGE_SEQ_GAP", "BRIDGE_BAD_COMMAND").
using DropCounters = std::map<std::string, long>;

/// The outcome of one packet: accepted, or the tag it was dropped under.
struct PacketResult {
  bool accepted = false;
  std::string tag;       ///< empty when accepted
  double delay_s = 0.0;  ///< arrival minus the packet's stamp in PC time (its device clock's)
};

class BaseBridge {
 public:
  explicit BaseBridge(const BridgeOptions& options);

  // ---- commands from ROS --------------------------------------------------------------
  /// Wheel rim speeds (m/s). Non-finite: dropped (BRIDGE_BAD_COMMAND), the last good
  /// command stays until it times out. Beyond max speed: scaled down together, keeping
  /// the curvature (BRIDGE_CLAMPED counted).
  bool setWheelSpeeds(double t_s, double left_mps, double right_mps);
  /// Twist (v m/s, omega rad/s) -> wheel speeds with the wheel base, then as above.
  bool setTwist(double t_s, double v_mps, double omega_radps);

  /// One control period: the motor command to send now (seq numbered, +1 per call).
  MotorCommand control(double t_s, double dt_s);

  // ---- packets from the microcontroller ----------------------------------------------
  PacketResult onEncoderPacket(double t_s, const void* data, size_t size);
  PacketResult onSonarPacket(double t_s, const void* data, size_t size);
  PacketResult onStatusPacket(double t_s, const void* data, size_t size);

  // ---- state for the wrapper -----------------------------------------------------------
  const OdometryState& odometry() const { return odometry_.state(); }
  bool odometryInitialized() const { return odometry_.initialized(); }
  /// Increments each time an encoder sample moved the odometry (the wrapper publishes then).
  long odometryUpdates() const { return odometry_updates_; }
  const std::optional<SonarSweep>& lastSonar() const { return last_sonar_; }
  const std::optional<McuStatus>& lastStatus() const { return last_status_; }
  const DropCounters& drops() const { return drops_; }
  long packetsAccepted() const { return accepted_; }
  bool commandTimedOut(double t_s) const;
  bool encodersStale(double t_s) const;
  bool statusStale(double t_s) const;
  int32_t lastSentSeq() const { return seq_ - 1; }
  const BridgeOptions& options() const { return options_; }
  /// The microcontroller's clock (encoder and status packets) and the ultrasonic board's.
  const DeviceClock& mcuClock() const { return mcu_clock_; }
  const DeviceClock& sonarClock() const { return sonar_clock_; }

 private:
  PacketResult drop(const std::string& tag);
  /// Sequence bookkeeping for one stream: false (and counted) when out of order or a
  /// duplicate; a gap is counted but accepted (the data are cumulative or independent).
  bool checkSequence(const char* stream, int32_t seq, std::optional<int32_t>* last);

  BridgeOptions options_;
  EncoderOdometry odometry_;
  WheelController left_, right_;
  DeviceClock mcu_clock_, sonar_clock_;
  double target_left_ = 0.0, target_right_ = 0.0;
  std::optional<double> command_t_s_;
  std::optional<double> encoder_t_s_, status_t_s_;
  std::optional<int32_t> encoder_seq_, sonar_seq_;
  std::optional<double> status_device_t_s_;
  std::optional<SonarSweep> last_sonar_;
  std::optional<McuStatus> last_status_;
  int32_t seq_ = 0;
  long odometry_updates_ = 0;
  long accepted_ = 0;
  DropCounters drops_;
};

}  // namespace nav_drivers
