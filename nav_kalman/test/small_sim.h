// A small generator for the localizer tests: a differential drive on a known trajectory,
// its encoders at 100 Hz as a real robot's are (realistic odometry, as in every shipped
// world: the left wheel 0.5 % larger than the nominal radius the localizer assumes, each
// wheel slipping by slip_sigma per 1 ms step, whole ticks of ticks_per_rev a turn, speeds
// from the counts), and NAV200 scans whose head turns counter-clockwise once per scan, each
// reflector seen at the instant the head passes it, with uniform range noise (+- pct) and
// bearing noise. Seeded, deterministic.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "nav_kalman/localizer.h"

namespace nav_kalman::testing {

struct SmallSim {
  double wheel_radius = 0.075, wheel_base = 0.40;
  double v = 0.45, omega = 0.15;        // body velocity
  Eigen::Vector3d pose{1.0, 1.0, 0.3};  // true base_link in map
  double left = 0.0, right = 0.0;       // true wheel angles (rad)
  // Odometry's errors (0, 0, 0: exact wheel angles).
  double left_radius_error = 0.005;  ///< the left wheel's true radius is this much larger
  double slip_sigma = 0.05;          ///< relative ground-vs-wheel noise per 1 ms step
  int ticks_per_rev = 2048;          ///< 0: no quantisation
  double t = 0.0;
  Mount mount{0.05, 0.0, 0.0};
  std::map<int, Eigen::Vector2d> reflectors{{1, {0.0, 1.0}}, {2, {0.0, 3.0}}, {3, {0.0, 5.0}},
                                            {4, {2.5, 5.5}}, {5, {5.0, 4.5}}, {6, {5.0, 2.5}},
                                            {7, {5.0, 0.5}}, {8, {2.0, 0.0}}};
  double range_noise_pct = 3.0, bearing_noise_deg = 0.1, scan_period = 0.125;
  bool labelled = true;
  Eigen::Vector2d measurement_offset{0.0, 0.0};  ///< NAV200 data as if from here (Fig. 7 a)
  std::mt19937 rng{42};
  std::mt19937 slip_rng{4242};  ///< its own stream: the scans stay those of rng

  /// Advances the true motion by dt (exact arc), the wheel angles with it.
  void step(double dt) {
    const double ds = v * dt, dth = omega * dt;
    if (std::abs(dth) > 1e-12) {
      const double r = ds / dth;
      pose.x() += r * (std::sin(pose.z() + dth) - std::sin(pose.z()));
      pose.y() += -r * (std::cos(pose.z() + dth) - std::cos(pose.z()));
    } else {
      pose.x() += ds * std::cos(pose.z());
      pose.y() += ds * std::sin(pose.z());
    }
    pose.z() += dth;
    // The ground moved (ds, dth); each wheel turned that far over its true radius, less
    // what it slipped.
    std::normal_distribution<double> slip(0.0, slip_sigma);
    const double slip_l = slip_sigma > 0.0 ? slip(slip_rng) : 0.0;
    const double slip_r = slip_sigma > 0.0 ? slip(slip_rng) : 0.0;
    left +=
        (ds - 0.5 * wheel_base * dth) / (wheel_radius * (1.0 + left_radius_error)) / (1.0 + slip_l);
    right += (ds + 0.5 * wheel_base * dth) / wheel_radius / (1.0 + slip_r);
    t += dt;
  }

  /// An angle as the encoder reports it: whole ticks.
  double counted(double angle) const {
    if (ticks_per_rev <= 0) return angle;
    const double tick = 2.0 * M_PI / ticks_per_rev;
    return std::floor(angle / tick) * tick;
  }

  /// The encoders now: counted angles, speeds from the counts since the last sample.
  WheelSample wheels() {
    const double l = counted(left), r = counted(right);
    const double dt = t - last_sample_t_;
    WheelSample w{t, l, r, dt > 0.0 ? (l - last_left_) / dt : 0.0,
                  dt > 0.0 ? (r - last_right_) / dt : 0.0};
    last_sample_t_ = t;
    last_left_ = l;
    last_right_ = r;
    return w;
  }

  struct Tick {
    WheelSample wheels;
    Eigen::Vector3d truth;
  };

  /// Drives one revolution of the head (from now, at 1 ms steps), collecting each
  /// reflector when the head passes its bearing. Wheel samples every 10 ms, with the true
  /// pose at that instant, go to `ticks`.
  ReflectorScan scan(std::vector<Tick>* ticks) {
    ReflectorScan s;
    s.stamp_s = t;
    s.scan_time_s = scan_period;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::map<int, double> last_angle;
    const int steps = static_cast<int>(std::lround(scan_period / 0.001));
    for (int k = 0; k < steps; ++k) {
      const double head = 2.0 * M_PI * k / steps;
      const double head_next = 2.0 * M_PI * (k + 1) / steps;
      for (const auto& [id, m] : reflectors) {
        const double c = std::cos(pose.z()), sn = std::sin(pose.z());
        const Eigen::Vector2d ps = Eigen::Vector2d(pose.x() + c * mount.x_m - sn * mount.y_m,
                                                   pose.y() + sn * mount.x_m + c * mount.y_m) +
                                   measurement_offset;
        double b = std::atan2(m.y() - ps.y(), m.x() - ps.x()) - pose.z() - mount.yaw_rad;
        b = std::fmod(b, 2 * M_PI);
        if (b < 0) b += 2 * M_PI;
        if (b >= head && b < head_next) {
          const double r = (m - ps).norm();
          s.range_m.push_back(r * (1.0 + range_noise_pct / 100.0 * unit(rng)));
          double bn = b + bearing_noise_deg * M_PI / 180.0 * unit(rng);
          bn = std::fmod(bn + 2 * M_PI, 2 * M_PI);
          s.bearing_rad.push_back(bn);
          s.id.push_back(labelled ? id : -1);
        }
      }
      step(0.001);
      if (ticks && (std::lround(t * 1000.0) % 10 == 0)) ticks->push_back({wheels(), pose});
    }
    return s;
  }

 private:
  double last_sample_t_ = 0.0, last_left_ = 0.0, last_right_ = 0.0;
};

}  // namespace nav_kalman::testing
