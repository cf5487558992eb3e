// An exact shortest-path reference for the tests, independent of the planner's code: every
// sequence of circles the path may wrap (each with its direction of travel) is tried in
// closed form, by depth-first search, and the shortest collision-free one is kept.
//
// A locally shortest path among circles is a chain of tangent segments and arcs (start ->
// tangent -> arc on circle 1 -> bitangent -> ... -> arc on circle k -> tangent -> goal).
// Given the sequence and the directions, every tangent point is fixed: travelling with
// direction t around a circle of radius r in orientation d (+1 counter-clockwise) touches it
// at c + d r right(t), so a segment from (c_a, r_a, d_a) to (c_b, r_b, d_b) has
// (c_b - c_a) . right(t) = d_a r_a - d_b r_b, which gives t in closed form (a point is a
// circle of radius 0). Only the geometry below is used: no function of nav_tangent but the
// Circle type. A circle may be wrapped more than once (a small circle bulging out of a big
// one is wrapped big, small, big), never twice in a row.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "nav_tangent/geometry.h"

namespace nav_tangent::testing {

class BruteForceShortestPath {
 public:
  /// `upper_bound_m`: the length of any collision-free path (or infinity); the search
  /// prunes what cannot beat it, so a correct bound changes nothing but the time taken.
  BruteForceShortestPath(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                         std::vector<Circle> circles, double upper_bound_m,
                         double tolerance_m = 1e-9)
      : start_(start),
        goal_(goal),
        circles_(std::move(circles)),
        tol_(tolerance_m),
        best_(upper_bound_m),
        max_arcs_(2 * static_cast<int>(circles_.size()) + 2) {}

  /// Length of the shortest collision-free path, infinity when there is none (shorter
  /// than the upper bound).
  double solve() {
    if (segmentClear(start_, goal_)) return (goal_ - start_).norm();
    found_ = false;
    extend(-1, 0, 0.0, 0.0, 0);
    return found_ ? best_ : std::numeric_limits<double>::infinity();
  }

  /// Circles wrapped by the best path, in order (+1 + index: counter-clockwise, -1 - index:
  /// clockwise), for a failure message.
  const std::vector<int>& sequence() const { return best_sequence_; }

  /// Number of partial paths tried (for the test's log).
  long long tried() const { return tried_; }

 private:
  static double wrap2pi(double a) {
    a = std::fmod(a, 2.0 * M_PI);
    return a < 0.0 ? a + 2.0 * M_PI : a;
  }

  /// The segment from (ca, ra, da) to (cb, rb, db): its two tangent points, or nothing when
  /// the geometry has no such tangent (a point inside the circle, nested circles).
  static std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> tangent(
      const Eigen::Vector2d& ca, double ra, int da, const Eigen::Vector2d& cb, double rb, int db) {
    const Eigen::Vector2d delta = cb - ca;
    const double dist = delta.norm();
    const double k = da * ra - db * rb;
    if (dist <= 0.0 || std::abs(k) > dist) return std::nullopt;
    const double theta = std::atan2(delta.y(), delta.x()) + std::asin(k / dist);
    const Eigen::Vector2d right(std::sin(theta), -std::cos(theta));
    return std::make_pair(Eigen::Vector2d(ca + da * ra * right),
                          Eigen::Vector2d(cb + db * rb * right));
  }

  /// No circle's interior (shrunk by the tolerance) meets segment ab.
  bool segmentClear(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    for (const auto& c : circles_) {
      const double t = len2 > 0.0 ? std::clamp((c.center - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      if ((a + t * ab - c.center).norm() < c.radius - tol_) return false;
    }
    return true;
  }

  /// The arc of circle i from angle `from` sweeping `sweep` (>= 0) in orientation d meets no
  /// other circle's interior.
  bool arcClear(int i, double from, double sweep, int d) const {
    const Circle& ci = circles_[i];
    auto at = [&](double a) {
      return Eigen::Vector2d(ci.center + ci.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    };
    for (size_t j = 0; j < circles_.size(); ++j) {
      if (static_cast<int>(j) == i) continue;
      const Circle& cj = circles_[j];
      const Eigen::Vector2d to_j = cj.center - ci.center;
      const double centre_dist = to_j.norm();
      double nearest =
          std::min((at(from) - cj.center).norm(), (at(from + d * sweep) - cj.center).norm());
      if (centre_dist > 0.0) {
        const double toward = std::atan2(to_j.y(), to_j.x());
        const double offset = d > 0 ? wrap2pi(toward - from) : wrap2pi(from - toward);
        if (offset <= sweep) nearest = std::abs(centre_dist - ci.radius);
      } else {
        nearest = ci.radius;
      }
      if (nearest < cj.radius - tol_) return false;
    }
    return true;
  }

  /// From the arrival on circle `cur` at angle `arrival_angle`, orientation `dir` (or from
  /// the start when cur < 0), `length` so far, `arcs` circles wrapped.
  void extend(int cur, int dir, double arrival_angle, double length, int arcs) {
    const int n = static_cast<int>(circles_.size());
    for (int next = -1; next < n; ++next) {  // -1: the goal
      if (next == cur && cur >= 0) continue;
      if (next >= 0 && arcs >= max_arcs_) continue;
      for (int next_dir : {1, -1}) {
        if (next < 0 && next_dir < 0) continue;
        ++tried_;
        const Eigen::Vector2d ca = cur < 0 ? start_ : circles_[cur].center;
        const double ra = cur < 0 ? 0.0 : circles_[cur].radius;
        const Eigen::Vector2d cb = next < 0 ? goal_ : circles_[next].center;
        const double rb = next < 0 ? 0.0 : circles_[next].radius;
        const auto seg = tangent(ca, ra, cur < 0 ? 0 : dir, cb, rb, next < 0 ? 0 : next_dir);
        if (!seg) continue;
        double arc = 0.0;
        if (cur >= 0) {
          const Eigen::Vector2d out = seg->first - circles_[cur].center;
          const double leave = std::atan2(out.y(), out.x());
          const double sweep =
              dir > 0 ? wrap2pi(leave - arrival_angle) : wrap2pi(arrival_angle - leave);
          if (!arcClear(cur, arrival_angle, sweep, dir)) continue;
          arc = circles_[cur].radius * sweep;
        }
        const double reached = length + arc + (seg->second - seg->first).norm();
        if (reached + (goal_ - seg->second).norm() >= best_) continue;
        if (!segmentClear(seg->first, seg->second)) continue;
        path_.push_back(next < 0 ? 0 : next_dir * (next + 1));
        if (next < 0) {
          best_ = reached;
          found_ = true;
          best_sequence_.assign(path_.begin(), path_.end() - 1);
        } else {
          const Eigen::Vector2d in = seg->second - circles_[next].center;
          extend(next, next_dir, std::atan2(in.y(), in.x()), reached, arcs + 1);
        }
        path_.pop_back();
      }
    }
  }

  Eigen::Vector2d start_, goal_;
  std::vector<Circle> circles_;
  double tol_;
  double best_;
  int max_arcs_;
  bool found_ = false;
  long long tried_ = 0;
  std::vector<int> path_, best_sequence_;
};

}  // namespace nav_tangent::testing
