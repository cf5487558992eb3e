// Helpers every package shares, ROS-free: pi, the angle wraps (one contract each), unit
// conversions and the one configuration error. No package defines its own.
#pragma once

#include <cmath>
#include <stdexcept>

namespace nav_world {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;

/// `angle` wrapped to (-pi, pi] (the convention of ROS's angles::normalize_angle): pi stays
/// pi, -pi becomes pi. Not finite in, NaN out.
inline double wrapPi(double angle) {
  double a = std::fmod(angle + kPi, kTwoPi);  // (-2 pi, 2 pi)
  if (a <= 0.0) a += kTwoPi;                  // (0, 2 pi]
  return a - kPi;
}

/// `angle` wrapped to [0, 2 pi). Not finite in, NaN out.
inline double wrapTwoPi(double angle) {
  double a = std::fmod(angle, kTwoPi);  // (-2 pi, 2 pi)
  if (a < 0.0) a += kTwoPi;             // [0, 2 pi], 2 pi only by rounding of a tiny -a
  return a >= kTwoPi ? 0.0 : a;
}

/// Thrown by an options struct's validate() (PlannerOptions, ControllerOptions,
/// LocalizerOptions, ...) for a configuration that cannot work; the message names the field.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace nav_world
