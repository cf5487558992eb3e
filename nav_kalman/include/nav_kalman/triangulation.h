// The paper's "Triangular method": the robot pose from the ranges and bearings of three or
// more known reflectors, without any prior (initialisation, and recovery when the filter
// has lost track).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "nav_kalman/ekf.h"

namespace nav_kalman {

struct MatchedObservation {
  Eigen::Vector2d reflector;  ///< map position (m)
  double range_m = 0.0;
  double bearing_rad = 0.0;  ///< counter-clockwise in nav200_link
};

struct TriangulationResult {
  Eigen::Vector3d pose;         ///< base_link in map: x, y (m), yaw (rad)
  double rms_normalized = 0.0;  ///< RMS of the residuals in units of their sigmas
};

/// Weighted least squares (Gauss-Newton) over the ranges and bearings of >= 3
/// observations; the heading is found first by a coarse search (the candidate sensor
/// positions m_i - r_i u(psi + b_i) agree best at the true psi). nullopt with fewer than 3
/// observations, reflectors in a degenerate layout, or no convergence.
std::optional<TriangulationResult> triangulate(const std::vector<MatchedObservation>& observations,
                                               const Mount& mount, double range_sigma_fraction,
                                               double range_sigma_min_m, double bearing_sigma_rad);

}  // namespace nav_kalman
