#include "nav_drivers/encoder_odometry.h"

#include <cmath>
#include <stdexcept>

#include <nav_world/common.h>

namespace nav_drivers {
namespace {

using nav_world::kPi;

using nav_world::wrapPi;

}  // namespace

void OdometryOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("OdometryOptions: ") + what);
  };
  require(std::isfinite(wheel_radius_m) && wheel_radius_m > 0.0, "wheel_radius_m must be > 0");
  require(std::isfinite(wheel_base_m) && wheel_base_m > 0.0, "wheel_base_m must be > 0");
  require(encoder_ticks_per_rev > 0, "encoder_ticks_per_rev must be > 0");
  require(counter_bits >= 16 && counter_bits <= 32, "counter_bits must be in [16, 32]");
  require(std::isfinite(max_plausible_speed_mps) && max_plausible_speed_mps > 0.0,
          "max_plausible_speed_mps must be > 0");
}

const char* toString(OdometryReject r) {
  switch (r) {
    case OdometryReject::kNotMonotonic:
      return "device time not increasing";
    case OdometryReject::kImplausible:
      return "implausible counter jump (counters re-referenced)";
  }
  return "?";
}

EncoderOdometry::EncoderOdometry(const OdometryOptions& options) : options_(options) {
  options_.validate();
  rad_per_tick_ = 2.0 * kPi / options_.encoder_ticks_per_rev;
}

void EncoderOdometry::reset() {
  state_ = OdometryState{};
  have_reference_ = false;
}

void EncoderOdometry::restart() {
  have_reference_ = false;
  state_.left_radps = state_.right_radps = state_.v_mps = state_.omega_radps = 0.0;
}

int64_t EncoderOdometry::tickDelta(int32_t previous, int32_t current) const {
  // Both readings as unsigned counters of counter_bits bits; their difference modulo
  // 2^bits, read as a signed number in [-2^(bits-1), 2^(bits-1)).
  const uint64_t modulus = uint64_t{1} << options_.counter_bits;
  const uint64_t mask = modulus - 1;
  const uint64_t a = static_cast<uint64_t>(static_cast<uint32_t>(previous)) & mask;
  const uint64_t b = static_cast<uint64_t>(static_cast<uint32_t>(current)) & mask;
  const uint64_t d = (b - a) & mask;
  const auto half = static_cast<int64_t>(modulus / 2);
  const auto signed_d = static_cast<int64_t>(d);
  return signed_d >= half ? signed_d - static_cast<int64_t>(modulus) : signed_d;
}

std::optional<OdometryReject> EncoderOdometry::update(double t_s, int32_t left_ticks,
                                                      int32_t right_ticks) {
  if (!have_reference_) {
    have_reference_ = true;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    state_.t_s = t_s;
    return std::nullopt;
  }
  const double dt = t_s - state_.t_s;
  if (!(dt > 0.0)) return OdometryReject::kNotMonotonic;
  const double dl_rad = static_cast<double>(tickDelta(last_left_, left_ticks)) * rad_per_tick_;
  const double dr_rad = static_cast<double>(tickDelta(last_right_, right_ticks)) * rad_per_tick_;
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  const double r = options_.wheel_radius_m;
  // One tick of slack: a slow wheel may show a tick within a very short interval.
  const double max_rad = options_.max_plausible_speed_mps * dt / r + 2.0 * rad_per_tick_;
  if (std::abs(dl_rad) > max_rad || std::abs(dr_rad) > max_rad) {
    state_.t_s = t_s;  // new reference: the counters jumped, the motion is unknown
    state_.left_radps = state_.right_radps = state_.v_mps = state_.omega_radps = 0.0;
    return OdometryReject::kImplausible;
  }
  // (1) Wheel angles and speeds.
  state_.left_rad += dl_rad;
  state_.right_rad += dr_rad;
  state_.left_radps = dl_rad / dt;
  state_.right_radps = dr_rad / dt;
  // (2) Exact arc: ds = (dl + dr)/2, dth = (dr - dl)/b.
  const double dl = dl_rad * r, dr = dr_rad * r;
  const double ds = 0.5 * (dl + dr), dth = (dr - dl) / options_.wheel_base_m;
  const double th = state_.yaw_rad;
  if (std::abs(dth) < 1e-9) {
    state_.x_m += ds * std::cos(th + 0.5 * dth);
    state_.y_m += ds * std::sin(th + 0.5 * dth);
  } else {
    const double radius = ds / dth;
    state_.x_m += radius * (std::sin(th + dth) - std::sin(th));
    state_.y_m -= radius * (std::cos(th + dth) - std::cos(th));
  }
  state_.yaw_rad = wrapPi(th + dth);
  state_.v_mps = ds / dt;
  state_.omega_radps = dth / dt;
  state_.t_s = t_s;
  return std::nullopt;
}

}  // namespace nav_drivers
