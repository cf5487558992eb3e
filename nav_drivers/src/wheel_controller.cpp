#include "nav_drivers/wheel_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace nav_drivers {

void WheelControlOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("WheelControlOptions: ") + what);
  };
  require(std::isfinite(speed_at_full_duty_mps) && speed_at_full_duty_mps > 0.0,
          "speed_at_full_duty_mps must be > 0");
  require(std::isfinite(dead_band) && dead_band >= 0.0 && dead_band < 1.0,
          "dead_band must be in [0, 1)");
  require(std::isfinite(kp_per_mps) && kp_per_mps >= 0.0, "kp_per_mps must be >= 0");
  require(std::isfinite(ki_per_m) && ki_per_m >= 0.0, "ki_per_m must be >= 0");
  require(std::isfinite(integral_limit) && integral_limit >= 0.0, "integral_limit must be >= 0");
  require(std::isfinite(max_duty) && max_duty > 0.0 && max_duty <= 1.0,
          "max_duty must be in (0, 1]");
  require(std::isfinite(max_speed_mps) && max_speed_mps > 0.0, "max_speed_mps must be > 0");
  require(std::isfinite(max_accel_mps2) && max_accel_mps2 > 0.0, "max_accel_mps2 must be > 0");
}

WheelController::WheelController(const WheelControlOptions& options) : options_(options) {
  options_.validate();
}

void WheelController::reset() {
  ramped_mps_ = 0.0;
  integral_m_ = 0.0;
}

double WheelController::feedForward(double speed_mps) const {
  if (speed_mps == 0.0) return 0.0;
  const double magnitude = options_.dead_band + std::abs(speed_mps) /
                                                    options_.speed_at_full_duty_mps *
                                                    (1.0 - options_.dead_band);
  return std::copysign(magnitude, speed_mps);
}

double WheelController::step(double target_mps, double measured_mps, double dt_s) {
  // (1) Target clamped to the speed limit and ramped by the acceleration limit.
  const double target = std::clamp(target_mps, -options_.max_speed_mps, options_.max_speed_mps);
  const double max_change = options_.max_accel_mps2 * dt_s;
  ramped_mps_ += std::clamp(target - ramped_mps_, -max_change, max_change);
  // (2) At rest with a zero target: no duty, no integral (the motor brakes or coasts).
  const double error = ramped_mps_ - measured_mps;
  if (ramped_mps_ == 0.0 && target == 0.0 && std::abs(measured_mps) < 1e-3) {
    integral_m_ = 0.0;
    return 0.0;
  }
  // (3) u = ff + kp e + ki integral(e), clamped; integrate only when not saturated.
  const double unclamped_no_i = feedForward(ramped_mps_) + options_.kp_per_mps * error;
  double candidate = integral_m_ + error * dt_s;
  if (options_.ki_per_m > 0.0) {
    const double limit = options_.integral_limit / options_.ki_per_m;
    candidate = std::clamp(candidate, -limit, limit);
  }
  const double u_candidate = unclamped_no_i + options_.ki_per_m * candidate;
  if (std::abs(u_candidate) <= options_.max_duty) integral_m_ = candidate;
  const double u = unclamped_no_i + options_.ki_per_m * integral_m_;
  return std::clamp(u, -options_.max_duty, options_.max_duty);
}

}  // namespace nav_drivers
