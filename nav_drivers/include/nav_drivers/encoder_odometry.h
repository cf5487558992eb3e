// Wheel odometry from the microcontroller's quadrature counters (ROS-free).
//
// The counters are cumulative and wrap at 2^counter_bits (16-bit timers on small
// microcontrollers, 32 bits on ours): each sample's change is taken modulo 2^bits as a
// signed number, so a wrap is invisible as long as a wheel turns less than half the
// counter range between two samples. The pose is integrated exactly for the circular arc
// a differential drive drives when both wheel speeds are constant over the sample:
//
//   ds = (dl + dr) / 2, dth = (dr - dl) / b
//   dth != 0:  x += ds/dth (sin(th + dth) - sin th),  y -= ds/dth (cos(th + dth) - cos th)
//   dth == 0:  x += ds cos th,                         y += ds sin th
//
// Frames: odom (x, y, yaw, REP 105), wheel angles in rad, forward positive (SPEC.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace nav_drivers {

struct OdometryOptions {
  // The robot's geometry: the world file's robot section (no defaults here).
  double wheel_radius_m = 0.0;
  double wheel_base_m = 0.0;
  int encoder_ticks_per_rev = 0;  ///< counts per wheel revolution (after quadrature)
  int counter_bits = 32;          ///< 16..32: where the counters wrap
  /// A sample whose wheel motion needs more than this rim speed is a corrupt or reset
  /// counter: it is dropped and the counters are taken as the new reference.
  double max_plausible_speed_mps = 1.5;
  void validate() const;  ///< throws std::invalid_argument naming the field
};

struct OdometryState {
  double t_s = 0.0;                        ///< device time of the sample
  double left_rad = 0.0, right_rad = 0.0;  ///< cumulative wheel angles, unwrapped
  double left_radps = 0.0, right_radps = 0.0;
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  ///< odom frame, yaw in (-pi, pi]
  double v_mps = 0.0, omega_radps = 0.0;       ///< base_link twist
};

/// Why a sample was not integrated.
enum class OdometryReject {
  kNotMonotonic,  ///< device time not after the previous sample's
  kImplausible,   ///< wheel motion beyond max_plausible_speed_mps: counters re-referenced
};

const char* toString(OdometryReject r);

class EncoderOdometry {
 public:
  explicit EncoderOdometry(const OdometryOptions& options);

  /// Integrates one counter sample taken at device time t_s. The first sample only sets
  /// the reference (no motion). Returns the reason when the sample is not integrated;
  /// the state then stays at the last good sample.
  std::optional<OdometryReject> update(double t_s, int32_t left_ticks, int32_t right_ticks);

  const OdometryState& state() const { return state_; }
  bool initialized() const { return have_reference_; }
  /// Change of a counter between two raw readings, wrap-around taken into account.
  int64_t tickDelta(int32_t previous, int32_t current) const;
  void reset();  ///< forget the reference and the pose (next sample starts at 0)
  /// The device restarted (counters and clock from 0): the next sample is the new
  /// reference; the pose stays.
  void restart();

 private:
  OdometryOptions options_;
  double rad_per_tick_;
  OdometryState state_;
  bool have_reference_ = false;
  int32_t last_left_ = 0, last_right_ = 0;
};

}  // namespace nav_drivers
