// The LCM packets between the robot PC and the microcontroller / ultrasonic board
// (nav_drivers/lcm/*.lcm, SPEC.md "LCM channels"): plain structs in SI units, explicit
// field-by-field translators to and from the lcm-gen types, and a checked decoder that
// says why a packet is refused. No ROS here.
//
// Times are seconds since the Unix epoch (the packets carry microseconds, utime).
#pragma once

#include <nav_drivers/nav_lcm/mcu_status_t.hpp>
#include <nav_drivers/nav_lcm/motor_command_t.hpp>
#include <nav_drivers/nav_lcm/sim_wheels_t.hpp>
#include <nav_drivers/nav_lcm/sonar_ranges_t.hpp>
#include <nav_drivers/nav_lcm/wheel_encoders_t.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace nav_drivers {

/// The channel names (SPEC.md); the bridge takes them as parameters with these defaults.
struct Channels {
  std::string motor_command = "NAV_MOTOR_CMD";
  std::string encoders = "NAV_ENCODERS";
  std::string sonar = "NAV_SONAR";
  std::string status = "NAV_MCU_STATUS";
  std::string sim_wheels = "NAV_SIM_WHEELS";  ///< hardware-in-the-loop only
  std::string sim_sonar = "NAV_SIM_SONAR";    ///< hardware-in-the-loop only
};

struct MotorCommand {
  double t_s = 0.0;
  int32_t seq = 0;
  bool enable = false;
  double duty_left = 0.0, duty_right = 0.0;  ///< [-1, 1], forward positive
};

struct EncoderSample {
  double t_s = 0.0;
  int32_t seq = 0;
  int32_t left_ticks = 0, right_ticks = 0;
};

struct SonarSweep {
  double t_s = 0.0;
  int32_t seq = 0;
  std::vector<double> range_m;  ///< +inf: no echo, -inf: closer than the minimum
};

struct McuStatus {
  double t_s = 0.0;
  int32_t last_seq = -1;
  bool watchdog_tripped = false;
  int32_t fault_flags = 0;  ///< nav_lcm::mcu_status_t::FAULT_*
  double supply_voltage_v = 0.0;
  int32_t commands_applied = 0, commands_rejected = 0;
};

struct SimWheels {
  double t_s = 0.0;
  double left_mps = 0.0, right_mps = 0.0;
};

/// The most transducers a sonar packet may carry: bounds the allocation a packet can ask for.
constexpr int kMaxSonarCount = 64;

int64_t toUtime(double t_s);
double fromUtime(int64_t utime);

nav_lcm::motor_command_t toLcm(const MotorCommand& c);
nav_lcm::wheel_encoders_t toLcm(const EncoderSample& e);
nav_lcm::sonar_ranges_t toLcm(const SonarSweep& s);
nav_lcm::mcu_status_t toLcm(const McuStatus& s);
nav_lcm::sim_wheels_t toLcm(const SimWheels& w);
MotorCommand fromLcm(const nav_lcm::motor_command_t& m);
EncoderSample fromLcm(const nav_lcm::wheel_encoders_t& m);
SonarSweep fromLcm(const nav_lcm::sonar_ranges_t& m);
McuStatus fromLcm(const nav_lcm::mcu_status_t& m);
SimWheels fromLcm(const nav_lcm::sim_wheels_t& m);

/// Why a packet was refused; each has a stable tag for logs and diagnostics.
enum class PacketError {
  kShort,        ///< fewer bytes than the type's fixed part (or no fingerprint at all)
  kFingerprint,  ///< another type, or another version of this one
  kMalformed,    ///< sizes inconsistent (array count out of range, trailing bytes)
  kNonFinite,    ///< NaN where a number must be (an infinity only where the type allows it)
  kOutOfRange,   ///< a finite value outside its documented range
};
const char* tag(PacketError e);  ///< e.g. "LCM_SHORT"

/// Decodes one packet of type T, checking fingerprint, sizes and values first: a packet
/// that is refused never reaches the generated decoder's allocations.
std::variant<MotorCommand, PacketError> decodeMotorCommand(const void* data, size_t size);
std::variant<EncoderSample, PacketError> decodeEncoders(const void* data, size_t size);
std::variant<SonarSweep, PacketError> decodeSonar(const void* data, size_t size);
std::variant<McuStatus, PacketError> decodeStatus(const void* data, size_t size);
std::variant<SimWheels, PacketError> decodeSimWheels(const void* data, size_t size);

/// Encodes with the generated encoder (for the bridge's publisher and the tests).
template <class LcmType>
std::vector<uint8_t> encode(const LcmType& msg) {
  std::vector<uint8_t> buf(static_cast<size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

}  // namespace nav_drivers
