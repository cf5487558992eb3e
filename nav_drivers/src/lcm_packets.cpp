#include "nav_drivers/lcm_packets.h"

#include <cmath>
#include <cstring>

namespace nav_drivers {
namespace {

constexpr size_t kHashBytes = 8;

/// The first eight bytes of an LCM packet: the type's fingerprint, big-endian.
uint64_t readFingerprint(const void* data) {
  const auto* b = static_cast<const uint8_t*>(data);
  uint64_t h = 0;
  for (size_t i = 0; i < kHashBytes; ++i) h = (h << 8) | b[i];
  return h;
}

int16_t readInt16BigEndian(const void* data, size_t offset) {
  const auto* b = static_cast<const uint8_t*>(data) + offset;
  return static_cast<int16_t>(static_cast<uint16_t>((b[0] << 8) | b[1]));
}

/// Fingerprint and exact size check, then the generated decoder. `fixed_size` is the
/// size of a packet of T with the given array count (the types have at most one array).
template <class T>
std::variant<T, PacketError> checkedDecode(const void* data, size_t size, size_t fixed_size) {
  if (data == nullptr || size < kHashBytes) return PacketError::kShort;
  if (readFingerprint(data) != static_cast<uint64_t>(T::getHash())) {
    return PacketError::kFingerprint;
  }
  if (size < fixed_size) return PacketError::kShort;
  if (size != fixed_size) return PacketError::kMalformed;
  T msg;
  if (msg.decode(data, 0, static_cast<int>(size)) != static_cast<int>(size)) {
    return PacketError::kMalformed;
  }
  return msg;
}

bool finite(double v) { return std::isfinite(v); }

/// LCM writes a boolean as one byte, 0 or 1; the generated decoder takes any other byte as
/// true. A packet with another byte there is broken, not a command to enable the motors.
bool isBoolean(const void* data, size_t offset) {
  return static_cast<const uint8_t*>(data)[offset] <= 1;
}
constexpr size_t kBooleanOffset = 8 + 8 + 4;  ///< after fingerprint, utime, an int32

}  // namespace

int64_t toUtime(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e6)); }
double fromUtime(int64_t utime) { return static_cast<double>(utime) * 1e-6; }

const char* tag(PacketError e) {
  switch (e) {
    case PacketError::kShort:
      return "LCM_SHORT";
    case PacketError::kFingerprint:
      return "LCM_FINGERPRINT";
    case PacketError::kMalformed:
      return "LCM_MALFORMED";
    case PacketError::kNonFinite:
      return "LCM_NON_FINITE";
    case PacketError::kOutOfRange:
      return "LCM_OUT_OF_RANGE";
  }
  return "LCM_?";
}

// ---- translators, field by field -------------------------------------------------------

nav_lcm::motor_command_t toLcm(const MotorCommand& c) {
  nav_lcm::motor_command_t m;
  m.utime = toUtime(c.t_s);
  m.seq = c.seq;
  m.enable = c.enable;
  m.duty_left = static_cast<float>(c.duty_left);
  m.duty_right = static_cast<float>(c.duty_right);
  return m;
}

MotorCommand fromLcm(const nav_lcm::motor_command_t& m) {
  MotorCommand c;
  c.t_s = fromUtime(m.utime);
  c.seq = m.seq;
  c.enable = m.enable;
  c.duty_left = m.duty_left;
  c.duty_right = m.duty_right;
  return c;
}

nav_lcm::wheel_encoders_t toLcm(const EncoderSample& e) {
  nav_lcm::wheel_encoders_t m;
  m.utime = toUtime(e.t_s);
  m.seq = e.seq;
  m.left_ticks = e.left_ticks;
  m.right_ticks = e.right_ticks;
  return m;
}

EncoderSample fromLcm(const nav_lcm::wheel_encoders_t& m) {
  EncoderSample e;
  e.t_s = fromUtime(m.utime);
  e.seq = m.seq;
  e.left_ticks = m.left_ticks;
  e.right_ticks = m.right_ticks;
  return e;
}

nav_lcm::sonar_ranges_t toLcm(const SonarSweep& s) {
  nav_lcm::sonar_ranges_t m;
  m.utime = toUtime(s.t_s);
  m.seq = s.seq;
  m.count = static_cast<int16_t>(s.range_m.size());
  m.range_m.reserve(s.range_m.size());
  for (const double r : s.range_m) m.range_m.push_back(static_cast<float>(r));
  return m;
}

SonarSweep fromLcm(const nav_lcm::sonar_ranges_t& m) {
  SonarSweep s;
  s.t_s = fromUtime(m.utime);
  s.seq = m.seq;
  s.range_m.reserve(m.range_m.size());
  for (const float r : m.range_m) s.range_m.push_back(r);
  return s;
}

nav_lcm::mcu_status_t toLcm(const McuStatus& s) {
  nav_lcm::mcu_status_t m;
  m.utime = toUtime(s.t_s);
  m.last_seq = s.last_seq;
  m.watchdog_tripped = s.watchdog_tripped;
  m.fault_flags = s.fault_flags;
  m.supply_voltage = static_cast<float>(s.supply_voltage_v);
  m.commands_applied = s.commands_applied;
  m.commands_rejected = s.commands_rejected;
  return m;
}

McuStatus fromLcm(const nav_lcm::mcu_status_t& m) {
  McuStatus s;
  s.t_s = fromUtime(m.utime);
  s.last_seq = m.last_seq;
  s.watchdog_tripped = m.watchdog_tripped;
  s.fault_flags = m.fault_flags;
  s.supply_voltage_v = m.supply_voltage;
  s.commands_applied = m.commands_applied;
  s.commands_rejected = m.commands_rejected;
  return s;
}

nav_lcm::sim_wheels_t toLcm(const SimWheels& w) {
  nav_lcm::sim_wheels_t m;
  m.utime = toUtime(w.t_s);
  m.left_mps = w.left_mps;
  m.right_mps = w.right_mps;
  return m;
}

SimWheels fromLcm(const nav_lcm::sim_wheels_t& m) {
  SimWheels w;
  w.t_s = fromUtime(m.utime);
  w.left_mps = m.left_mps;
  w.right_mps = m.right_mps;
  return w;
}

// ---- checked decoders -------------------------------------------------------------------
// Fixed sizes: fingerprint 8, int64 8, int32 4, int16 2, boolean 1, float 4, double 8.

std::variant<MotorCommand, PacketError> decodeMotorCommand(const void* data, size_t size) {
  auto r = checkedDecode<nav_lcm::motor_command_t>(data, size, 8 + 8 + 4 + 1 + 4 + 4);
  if (auto* e = std::get_if<PacketError>(&r)) return *e;
  if (!isBoolean(data, kBooleanOffset)) return PacketError::kMalformed;  // enable
  const auto& m = std::get<nav_lcm::motor_command_t>(r);
  if (!finite(m.duty_left) || !finite(m.duty_right)) return PacketError::kNonFinite;
  if (std::abs(m.duty_left) > 1.0f || std::abs(m.duty_right) > 1.0f) {
    return PacketError::kOutOfRange;
  }
  return fromLcm(m);
}

std::variant<EncoderSample, PacketError> decodeEncoders(const void* data, size_t size) {
  auto r = checkedDecode<nav_lcm::wheel_encoders_t>(data, size, 8 + 8 + 4 + 4 + 4);
  if (auto* e = std::get_if<PacketError>(&r)) return *e;
  return fromLcm(std::get<nav_lcm::wheel_encoders_t>(r));
}

std::variant<SonarSweep, PacketError> decodeSonar(const void* data, size_t size) {
  constexpr size_t kCountOffset = 8 + 8 + 4;
  if (data == nullptr || size < kHashBytes) return PacketError::kShort;
  if (readFingerprint(data) != static_cast<uint64_t>(nav_lcm::sonar_ranges_t::getHash())) {
    return PacketError::kFingerprint;
  }
  if (size < kCountOffset + 2) return PacketError::kShort;
  const int16_t count = readInt16BigEndian(data, kCountOffset);
  if (count < 0 || count > kMaxSonarCount) return PacketError::kMalformed;
  auto r = checkedDecode<nav_lcm::sonar_ranges_t>(
      data, size, kCountOffset + 2 + 4 * static_cast<size_t>(count));
  if (auto* e = std::get_if<PacketError>(&r)) return *e;
  const auto& m = std::get<nav_lcm::sonar_ranges_t>(r);
  for (const float v : m.range_m) {
    if (std::isnan(v)) return PacketError::kNonFinite;
    if (std::isfinite(v) && v < 0.0f) return PacketError::kOutOfRange;
  }
  return fromLcm(m);
}

std::variant<McuStatus, PacketError> decodeStatus(const void* data, size_t size) {
  auto r = checkedDecode<nav_lcm::mcu_status_t>(data, size, 8 + 8 + 4 + 1 + 4 + 4 + 4 + 4);
  if (auto* e = std::get_if<PacketError>(&r)) return *e;
  if (!isBoolean(data, kBooleanOffset)) return PacketError::kMalformed;  // watchdog_tripped
  const auto& m = std::get<nav_lcm::mcu_status_t>(r);
  if (!finite(m.supply_voltage)) return PacketError::kNonFinite;
  if (m.supply_voltage < 0.0f) return PacketError::kOutOfRange;
  return fromLcm(m);
}

std::variant<SimWheels, PacketError> decodeSimWheels(const void* data, size_t size) {
  auto r = checkedDecode<nav_lcm::sim_wheels_t>(data, size, 8 + 8 + 8 + 8);
  if (auto* e = std::get_if<PacketError>(&r)) return *e;
  const auto& m = std::get<nav_lcm::sim_wheels_t>(r);
  if (!finite(m.left_mps) || !finite(m.right_mps)) return PacketError::kNonFinite;
  return fromLcm(m);
}

}  // namespace nav_drivers
