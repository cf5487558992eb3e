#include "nav_kalman/triangulation.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

#include <nav_world/common.h>

namespace nav_kalman {
namespace {
using nav_world::kPi;
}

std::optional<TriangulationResult> triangulate(const std::vector<MatchedObservation>& obs,
                                               const Mount& mount, double range_sigma_fraction,
                                               double range_sigma_min_m, double bearing_sigma_rad) {
  const size_t n = obs.size();
  if (n < 3) return std::nullopt;

  // (1) Coarse heading psi of the sensor: every observation gives a sensor position
  //     c_i(psi) = m_i - r_i (cos(psi + b_i), sin(psi + b_i)); take the psi (1 deg grid)
  //     where they scatter least.
  double best_psi = 0.0, best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 360; ++k) {
    const double psi = kPi * k / 180.0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> c(n);
    for (size_t i = 0; i < n; ++i) {
      const double a = psi + obs[i].bearing_rad;
      c[i] = obs[i].reflector - obs[i].range_m * Eigen::Vector2d(std::cos(a), std::sin(a));
      mean += c[i];
    }
    mean /= static_cast<double>(n);
    double cost = 0.0;
    for (const auto& ci : c) cost += (ci - mean).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best_psi = psi;
    }
  }
  Eigen::Vector3d sensor;  // x, y, psi of nav200_link in map
  {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& o : obs) {
      const double a = best_psi + o.bearing_rad;
      mean += o.reflector - o.range_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    sensor << mean / static_cast<double>(n), best_psi;
  }

  // (2) Gauss-Newton on the weighted range and bearing residuals.
  Eigen::VectorXd r(2 * n);
  for (int iter = 0; iter < 20; ++iter) {
    Eigen::MatrixXd J(2 * n, 3);
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d d = obs[i].reflector - sensor.head<2>();
      const double q = std::max(d.squaredNorm(), 1e-9), range = std::sqrt(q);
      const double sr = std::max(range_sigma_fraction * obs[i].range_m, range_sigma_min_m);
      r(2 * i) = (obs[i].range_m - range) / sr;
      r(2 * i + 1) =
          wrapPi(obs[i].bearing_rad - (std::atan2(d.y(), d.x()) - sensor(2))) / bearing_sigma_rad;
      // d residual / d (x, y, psi): the negated model Jacobian over sigma.
      J.row(2 * i) << d.x() / range / sr, d.y() / range / sr, 0.0;
      J.row(2 * i + 1) << -d.y() / q / bearing_sigma_rad, d.x() / q / bearing_sigma_rad,
          1.0 / bearing_sigma_rad;
    }
    const Eigen::Matrix3d JtJ = J.transpose() * J;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(JtJ);
    if (ldlt.info() != Eigen::Success || std::abs(JtJ.determinant()) < 1e-12) return std::nullopt;
    const Eigen::Vector3d step = -ldlt.solve(J.transpose() * r);
    if (!step.allFinite()) return std::nullopt;
    sensor += step;
    sensor(2) = wrapPi(sensor(2));
    if (step.head<2>().norm() < 1e-7 && std::abs(step(2)) < 1e-9) break;
  }
  // Final residuals at the solution.
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = obs[i].reflector - sensor.head<2>();
    const double range = d.norm();
    const double sr = std::max(range_sigma_fraction * obs[i].range_m, range_sigma_min_m);
    r(2 * i) = (obs[i].range_m - range) / sr;
    r(2 * i + 1) =
        wrapPi(obs[i].bearing_rad - (std::atan2(d.y(), d.x()) - sensor(2))) / bearing_sigma_rad;
  }

  // (3) Sensor pose to base_link pose: theta = psi - mount yaw, p = p_s - R(theta) t.
  TriangulationResult out;
  out.pose = basePoseFromSensor(sensor, mount);
  out.rms_normalized = std::sqrt(r.squaredNorm() / static_cast<double>(2 * n));
  if (!out.pose.allFinite()) return std::nullopt;
  return out;
}

}  // namespace nav_kalman
