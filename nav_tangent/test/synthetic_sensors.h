// Synthetic sensors for the obstacle detector's tests and benchmark: a rectangular room
// (0, 0) .. (x_max, y_max) with round obstacles, LMS291-like scans (181 beams over the
// front half, 1 deg apart, 8 m) and ultrasonic readings by the cone model, ray-cast
// exactly (independent of nav_sim's simulator).
#pragma once

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "nav_tangent/obstacle_detector.h"

namespace nav_tangent::synthetic {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct SensorWorld {
  double x_max = 5.0, y_max = 5.0;
  std::vector<Circle> obstacles;

  double cast(const Eigen::Vector2d& from, double angle) const {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    double best = kInf;
    for (const auto& c : obstacles) {
      const Eigen::Vector2d f = from - c.center;
      const double b = f.dot(u), disc = b * b - (f.squaredNorm() - c.radius * c.radius);
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0) best = std::min(best, t);
    }
    if (u.x() > 1e-12) best = std::min(best, (x_max - from.x()) / u.x());
    if (u.x() < -1e-12) best = std::min(best, -from.x() / u.x());
    if (u.y() > 1e-12) best = std::min(best, (y_max - from.y()) / u.y());
    if (u.y() < -1e-12) best = std::min(best, -from.y() / u.y());
    return best;
  }

  // 181 beams over the front half, 1 degree apart, range limit 8 m.
  LaserScanInput scan(const SensorPose& pose, double t, double sigma = 0.0,
                      unsigned seed = 1) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    LaserScanInput s;
    s.stamp_s = t;
    s.sensor = pose;
    s.angle_min_rad = -kPi / 2;
    s.angle_increment_rad = kPi / 180;
    s.range_min_m = 0.05;
    s.range_max_m = 8.0;
    for (int i = 0; i <= 180; ++i) {
      const double r =
          cast({pose.x, pose.y}, pose.yaw + s.angle_min_rad + i * s.angle_increment_rad);
      s.ranges.push_back(static_cast<float>(r <= 8.0 ? r + (sigma > 0 ? noise(rng) : 0.0) : kInf));
    }
    return s;
  }

  // The cone model: the nearest surface anywhere inside the cone.
  SonarInput sonar(const SensorPose& pose, double t) const {
    SonarInput s;
    s.stamp_s = t;
    s.sensor = pose;
    s.fov_rad = 0.5;
    s.min_range_m = 0.05;
    s.max_range_m = 3.0;
    const Eigen::Vector2d p(pose.x, pose.y);
    double r = kInf;
    for (int i = -10; i <= 10; ++i) r = std::min(r, cast(p, pose.yaw + 0.25 * i / 10.0));
    for (const auto& c : obstacles) {
      const Eigen::Vector2d d = c.center - p;
      const double off = std::abs(std::remainder(std::atan2(d.y(), d.x()) - pose.yaw, kTwoPi));
      if (off <= 0.25 + std::asin(c.radius / d.norm())) r = std::min(r, d.norm() - c.radius);
    }
    s.range_m = r <= s.max_range_m ? r : kInf;
    return s;
  }
};

}  // namespace nav_tangent::synthetic
