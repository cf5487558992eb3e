// An independent, slow shortest-path method for the tests: a dense visibility graph over
// regular polygons circumscribed about the collision circles, searched with O(V^2)
// Dijkstra. Every polygon edge touches its circle from outside, so every path it finds
// is collision-free: its length is an upper bound of the true shortest path, converging
// to it as the vertex count grows (an arc of angle phi becomes at most
// phi r tan(pi/M)/(pi/M) long).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <vector>

#include "nav_tangent/geometry.h"

namespace nav_tangent::testing {

inline double slowShortestPath(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                               const std::vector<Circle>& circles, int vertices_per_circle) {
  std::vector<Eigen::Vector2d> v{start, goal};
  const double stretch = 1.0 / std::cos(kPi / vertices_per_circle);
  for (const auto& c : circles) {
    for (int k = 0; k < vertices_per_circle; ++k) {
      const double a = kTwoPi * k / vertices_per_circle;
      v.emplace_back(c.center + c.radius * stretch * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  const size_t n = v.size();
  auto visible = [&](size_t i, size_t j) {
    for (const auto& c : circles) {
      if (segmentEntersCircle(v[i], v[j], c, 1e-9)) return false;
    }
    return true;
  };
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  dist[0] = 0.0;
  for (size_t iter = 0; iter < n; ++iter) {
    size_t u = n;
    for (size_t i = 0; i < n; ++i) {
      if (!done[i] && (u == n || dist[i] < dist[u])) u = i;
    }
    if (u == n || !std::isfinite(dist[u])) break;
    if (u == 1) return dist[1];
    done[u] = true;
    for (size_t w = 0; w < n; ++w) {
      if (done[w]) continue;
      const double alt = dist[u] + (v[w] - v[u]).norm();
      if (alt < dist[w] && visible(u, w)) dist[w] = alt;
    }
  }
  return dist[1];
}

}  // namespace nav_tangent::testing
