// Helpers every package shares, ROS-free: pi, the angle wraps (one contract each), unit
// conversions and the one configuration error. No package defines its own.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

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

/// The stack's frame names (REP 105; ../shared/SPEC.md, "Frames"), in one place. The nodes'
/// frame parameters default to these; the URDF generator names its links with them.
namespace frames {
constexpr char kMap[] = "map";
constexpr char kOdom[] = "odom";
constexpr char kBaseLink[] = "base_link";
constexpr char kNav200[] = "nav200_link";
constexpr char kLaser[] = "laser_link";
constexpr char kLeftWheel[] = "left_wheel";
constexpr char kRightWheel[] = "right_wheel";
/// The wheels' joints (the URDF names a link's joint "<link>_joint"): /joint_states.
constexpr char kLeftWheelJoint[] = "left_wheel_joint";
constexpr char kRightWheelJoint[] = "right_wheel_joint";

/// "sonar_<i>_link", transducer i of the ultrasonic ring (0 = rightmost).
inline std::string sonar(int i) { return "sonar_" + std::to_string(i) + "_link"; }

/// The transducer index of a frame named by sonar(i); -1 for any other name.
inline int sonarIndex(const std::string& frame) {
  const std::string prefix = "sonar_", suffix = "_link";
  if (frame.size() <= prefix.size() + suffix.size() || frame.compare(0, prefix.size(), prefix) ||
      frame.compare(frame.size() - suffix.size(), suffix.size(), suffix)) {
    return -1;
  }
  const std::string digits =
      frame.substr(prefix.size(), frame.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 3 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stoi(digits);
}
}  // namespace frames

}  // namespace nav_world
