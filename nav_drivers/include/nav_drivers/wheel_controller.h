// Wheel speed -> PWM duty for one wheel (ROS-free): a calibrated feed-forward plus a PI
// loop on the speed measured from the encoders, with the target rate-limited to the
// robot's wheel acceleration and the duty clamped.
//
//   v*  = target ramped by max_accel * dt, clamped to +-max_speed
//   ff  = sign(v*) (dead_band + |v*| / speed_at_full_duty (1 - dead_band)),  0 when v* = 0
//   u   = ff + kp (v* - v) + ki * integral(v* - v) dt,   clamped to +-max_duty
//
// The feed-forward inverts the motor's steady state (speed = speed_at_full_duty *
// (|duty| - dead_band) / (1 - dead_band) above the dead band), so the PI loop only trims
// load and battery differences. The integral stops while the duty is saturated
// (anti-windup) and is cleared when the target is zero and the wheel stands.
#pragma once

namespace nav_drivers {

struct WheelControlOptions {
  double speed_at_full_duty_mps = 0.6;  ///< calibrated: steady rim speed at duty 1
  double dead_band = 0.05;              ///< duty below which the motor does not turn
  double kp_per_mps = 0.8;              ///< duty per m/s of speed error
  double ki_per_m = 4.0;                ///< duty per metre of integrated speed error
  double integral_limit = 0.3;          ///< |ki * integral| at most this (duty)
  double max_duty = 1.0;                ///< in (0, 1]
  double max_speed_mps = 0.0;           ///< > 0: the world's robot.max_wheel_speed
  double max_accel_mps2 = 0.0;          ///< > 0: the world's robot.max_wheel_accel
  void validate() const;                ///< throws std::invalid_argument naming the field
};

class WheelController {
 public:
  explicit WheelController(const WheelControlOptions& options);

  /// One control period of dt_s: returns the duty in [-max_duty, max_duty].
  double step(double target_mps, double measured_mps, double dt_s);
  /// The duty that holds `speed_mps` in steady state without load (the feed-forward).
  double feedForward(double speed_mps) const;
  /// Back to rest: ramped target 0, integral cleared (after a brake or a timeout).
  void reset();
  double rampedTarget() const { return ramped_mps_; }

 private:
  WheelControlOptions options_;
  double ramped_mps_ = 0.0;
  double integral_m_ = 0.0;
};

}  // namespace nav_drivers
