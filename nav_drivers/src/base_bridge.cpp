#include "nav_drivers/base_bridge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nav_drivers {
namespace {

DeviceClockOptions clockOptions(const BridgeOptions& o) {
  DeviceClockOptions c = o.clock;
  c.late_s = o.max_packet_age_s;
  return c;
}

}  // namespace

void BridgeOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("BridgeOptions: ") + what);
  };
  odometry.validate();
  control.validate();
  clock.validate();
  require(std::isfinite(command_timeout_s) && command_timeout_s > 0.0,
          "command_timeout_s must be > 0");
  require(std::isfinite(encoder_timeout_s) && encoder_timeout_s > 0.0,
          "encoder_timeout_s must be > 0");
  require(std::isfinite(status_timeout_s) && status_timeout_s > 0.0,
          "status_timeout_s must be > 0");
  require(std::isfinite(max_packet_age_s) && max_packet_age_s >= 0.0,
          "max_packet_age_s must be >= 0");
  require(sonar_count >= 0 && sonar_count <= kMaxSonarCount, "sonar_count must be in [0, 64]");
  require(std::isfinite(min_supply_voltage_v) && min_supply_voltage_v >= 0.0,
          "min_supply_voltage_v must be >= 0");
}

BaseBridge::BaseBridge(const BridgeOptions& options)
    : options_(options),
      odometry_(options.odometry),
      left_(options.control),
      right_(options.control),
      mcu_clock_(clockOptions(options)),
      sonar_clock_(clockOptions(options)) {
  options_.validate();
}

PacketResult BaseBridge::drop(const std::string& tag) {
  ++drops_[tag];
  return {false, tag};
}

bool BaseBridge::checkSequence(const char* stream, int32_t seq, std::optional<int32_t>* last) {
  if (*last) {
    // Difference modulo 2^32: the counters may wrap after a long run.
    const auto diff =
        static_cast<int32_t>(static_cast<uint32_t>(seq) - static_cast<uint32_t>(**last));
    if (diff <= 0) {
      ++drops_[std::string("BRIDGE_OUT_OF_ORDER_") + stream];
      return false;
    }
    if (diff > 1) drops_[std::string("BRIDGE_SEQ_GAP_") + stream] += diff - 1;
  }
  *last = seq;
  return true;
}

bool BaseBridge::setWheelSpeeds(double t_s, double left_mps, double right_mps) {
  if (!std::isfinite(left_mps) || !std::isfinite(right_mps) || !std::isfinite(t_s)) {
    ++drops_["BRIDGE_BAD_COMMAND"];
    return false;
  }
  const double max = options_.control.max_speed_mps;
  const double biggest = std::max(std::abs(left_mps), std::abs(right_mps));
  if (biggest > max) {
    ++drops_["BRIDGE_CLAMPED"];  // counted, not dropped: scaled, curvature kept
    left_mps *= max / biggest;
    right_mps *= max / biggest;
  }
  target_left_ = left_mps;
  target_right_ = right_mps;
  command_t_s_ = t_s;
  return true;
}

bool BaseBridge::setTwist(double t_s, double v_mps, double omega_radps) {
  const double half_b = 0.5 * options_.odometry.wheel_base_m;
  return setWheelSpeeds(t_s, v_mps - omega_radps * half_b, v_mps + omega_radps * half_b);
}

bool BaseBridge::commandTimedOut(double t_s) const {
  return !command_t_s_ || t_s - *command_t_s_ > options_.command_timeout_s;
}

bool BaseBridge::encodersStale(double t_s) const {
  return !encoder_t_s_ || t_s - *encoder_t_s_ > options_.encoder_timeout_s;
}

bool BaseBridge::statusStale(double t_s) const {
  return !status_t_s_ || t_s - *status_t_s_ > options_.status_timeout_s;
}

MotorCommand BaseBridge::control(double t_s, double dt_s) {
  MotorCommand cmd;
  cmd.t_s = t_s;
  cmd.seq = seq_++;
  // (1) Brake on a command timeout or blind encoders: enable = false, duties 0, the
  //     controllers back at rest so that the restart ramps up from zero.
  if (commandTimedOut(t_s) || encodersStale(t_s) || !(dt_s > 0.0)) {
    left_.reset();
    right_.reset();
    return cmd;
  }
  // (2) Feed-forward + PI per wheel on the encoder speed (rim m/s).
  const double r = options_.odometry.wheel_radius_m;
  const auto& o = odometry_.state();
  cmd.enable = true;
  cmd.duty_left = left_.step(target_left_, o.left_radps * r, dt_s);
  cmd.duty_right = right_.step(target_right_, o.right_radps * r, dt_s);
  return cmd;
}

PacketResult BaseBridge::onEncoderPacket(double t_s, const void* data, size_t size) {
  const auto decoded = decodeEncoders(data, size);
  if (const auto* e = std::get_if<PacketError>(&decoded)) return drop(tag(*e));
  const auto& sample = std::get<EncoderSample>(decoded);
  const long resets = mcu_clock_.resets();
  const DeviceClock::Stamp stamp = mcu_clock_.observe(t_s, sample.t_s);
  if (mcu_clock_.resets() != resets) {
    // The microcontroller rebooted (or its clock was set): its counters start again.
    ++drops_["BRIDGE_CLOCK_RESET_MCU"];
    encoder_seq_.reset();
    status_device_t_s_.reset();
    odometry_.restart();
  }
  if (stamp.late) return drop("BRIDGE_STALE_ENCODERS");
  if (!checkSequence("ENCODERS", sample.seq, &encoder_seq_)) {
    return {false, "BRIDGE_OUT_OF_ORDER_ENCODERS"};
  }
  if (const auto reject = odometry_.update(sample.t_s, sample.left_ticks, sample.right_ticks)) {
    return drop(*reject == OdometryReject::kImplausible ? "BRIDGE_ENCODER_JUMP"
                                                        : "BRIDGE_ENCODER_TIME");
  }
  encoder_t_s_ = t_s;
  ++odometry_updates_;
  ++accepted_;
  return {true, "", stamp.delay_s};
}

PacketResult BaseBridge::onSonarPacket(double t_s, const void* data, size_t size) {
  auto decoded = decodeSonar(data, size);
  if (const auto* e = std::get_if<PacketError>(&decoded)) return drop(tag(*e));
  auto& sweep = std::get<SonarSweep>(decoded);
  if (static_cast<int>(sweep.range_m.size()) != options_.sonar_count) {
    return drop("BRIDGE_SONAR_COUNT");
  }
  const long resets = sonar_clock_.resets();
  const DeviceClock::Stamp stamp = sonar_clock_.observe(t_s, sweep.t_s);
  if (sonar_clock_.resets() != resets) {
    ++drops_["BRIDGE_CLOCK_RESET_SONAR"];
    sonar_seq_.reset();
  }
  if (stamp.late) return drop("BRIDGE_STALE_SONAR");
  if (!checkSequence("SONAR", sweep.seq, &sonar_seq_)) return {false, "BRIDGE_OUT_OF_ORDER_SONAR"};
  last_sonar_ = std::move(sweep);
  ++accepted_;
  return {true, "", stamp.delay_s};
}

PacketResult BaseBridge::onStatusPacket(double t_s, const void* data, size_t size) {
  const auto decoded = decodeStatus(data, size);
  if (const auto* e = std::get_if<PacketError>(&decoded)) return drop(tag(*e));
  const auto& status = std::get<McuStatus>(decoded);
  // Stamped by the microcontroller's clock, which its encoder packets (100 Hz) teach.
  if (mcu_clock_.valid() && mcu_clock_.stampOf(t_s, status.t_s).late) {
    return drop("BRIDGE_STALE_STATUS");
  }
  if (status_device_t_s_ && status.t_s <= *status_device_t_s_) {
    return drop("BRIDGE_OUT_OF_ORDER_STATUS");
  }
  status_device_t_s_ = status.t_s;
  status_t_s_ = t_s;
  last_status_ = status;
  ++accepted_;
  return {true, ""};
}

}  // namespace nav_drivers
