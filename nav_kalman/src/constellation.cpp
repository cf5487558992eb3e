#include "nav_kalman/constellation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "nav_kalman/triangulation.h"

namespace nav_kalman {
namespace {

using nav_world::ConfigError;
using nav_world::wrapPi;

bool finite(double v) { return std::isfinite(v); }

Eigen::Vector2d rotate(double angle, const Eigen::Vector2d& p) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

}  // namespace

void ConstellationOptions::validate() const {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("constellation option " + what);
  };
  check(finite(range_sigma_fraction) && range_sigma_fraction > 0.0,
        "range_sigma_fraction must be > 0");
  check(finite(range_sigma_min_m) && range_sigma_min_m > 0.0, "range_sigma_min_m must be > 0");
  check(finite(bearing_sigma_rad) && bearing_sigma_rad > 0.0, "bearing_sigma_rad must be > 0");
  check(finite(gate_sigmas) && gate_sigmas > 0.0, "gate_sigmas must be > 0");
  check(min_explained >= 3, "min_explained must be >= 3");
  check(finite(max_rms) && max_rms > 0.0, "max_rms must be > 0");
  check(finite(distinct_m) && distinct_m > 0.0, "distinct_m must be > 0");
  check(finite(distinct_rad) && distinct_rad > 0.0, "distinct_rad must be > 0");
}

ConstellationMatcher::ConstellationMatcher(const std::map<int, Eigen::Vector2d>& reflectors,
                                           const Mount& mount, const ConstellationOptions& options)
    : mount_(mount), options_(options) {
  options_.validate();
  for (const auto& [id, p] : reflectors) {
    if (!p.allFinite()) throw ConfigError("reflector " + std::to_string(id) + " is not finite");
    ids_.push_back(id);
    points_.push_back(p);
  }
  const int n = static_cast<int>(points_.size());
  pairs_.reserve(static_cast<size_t>(n * (n - 1) / 2));
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      pairs_.push_back(
          {(points_[static_cast<size_t>(b)] - points_[static_cast<size_t>(a)]).norm(), a, b});
    }
  }
  std::sort(pairs_.begin(), pairs_.end(),
            [](const MapPair& x, const MapPair& y) { return x.distance_m < y.distance_m; });
}

Eigen::Vector3d ConstellationMatcher::sensorOf(const Eigen::Vector3d& base) const {
  const Eigen::Vector2d p = base.head<2>() + rotate(base(2), {mount_.x_m, mount_.y_m});
  return {p.x(), p.y(), wrapPi(base(2) + mount_.yaw_rad)};
}

ConstellationMatcher::Scored ConstellationMatcher::score(const std::vector<Eigen::Vector2d>& points,
                                                         const std::vector<double>& sigma,
                                                         const Eigen::Vector3d& sensor) const {
  Scored s;
  s.index.assign(points.size(), -1);
  std::vector<double> best(points_.size(), 0.0);  // distance of the observation holding it
  std::vector<int> holder(points_.size(), -1);
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector2d p = sensor.head<2>() + rotate(sensor(2), points[k]);
    const double gate = options_.gate_sigmas * sigma[k];
    int nearest = -1;
    double nearest_d = gate;
    for (size_t m = 0; m < points_.size(); ++m) {
      const double d = (points_[m] - p).norm();
      if (d <= nearest_d) {
        nearest_d = d;
        nearest = static_cast<int>(m);
      }
    }
    if (nearest < 0) continue;
    const auto m = static_cast<size_t>(nearest);
    if (holder[m] >= 0) {
      if (best[m] <= nearest_d) continue;  // the reflector is another observation's
      s.index[static_cast<size_t>(holder[m])] = -1;
      --s.explained;
    }
    holder[m] = static_cast<int>(k);
    best[m] = nearest_d;
    s.index[k] = nearest;
    ++s.explained;
  }
  return s;
}

GlobalMatch ConstellationMatcher::match(const std::vector<RangeBearing>& observations) const {
  GlobalMatch out;
  const size_t n = observations.size();
  if (n < static_cast<size_t>(options_.min_explained) || points_.size() < 3) return out;
  // The observed reflectors in nav200_link, each with its position sigma.
  std::vector<Eigen::Vector2d> q(n);
  std::vector<double> sigma(n);
  for (size_t i = 0; i < n; ++i) {
    const double r = observations[i].range_m, b = observations[i].bearing_rad;
    if (!finite(r) || !finite(b) || r <= 0.0) return out;
    q[i] = r * Eigen::Vector2d(std::cos(b), std::sin(b));
    sigma[i] = std::max({options_.range_sigma_fraction * r, options_.range_sigma_min_m,
                         r * options_.bearing_sigma_rad});
  }
  std::vector<Eigen::Vector3d> tried;  // sensor poses already refined (or refused)
  auto seen = [&](const Eigen::Vector3d& sensor) {
    for (const auto& t : tried) {
      if ((t.head<2>() - sensor.head<2>()).norm() < options_.distinct_m &&
          std::abs(wrapPi(t(2) - sensor(2))) < options_.distinct_rad)
        return true;
    }
    return false;
  };
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d dq = q[j] - q[i];
      const double d = dq.norm();
      const double tol = options_.gate_sigmas * std::hypot(sigma[i], sigma[j]);
      auto it = std::lower_bound(pairs_.begin(), pairs_.end(), d - tol,
                                 [](const MapPair& p, double v) { return p.distance_m < v; });
      for (; it != pairs_.end() && it->distance_m <= d + tol; ++it) {
        for (int flip = 0; flip < 2; ++flip) {
          const Eigen::Vector2d& ma = points_[static_cast<size_t>(flip ? it->b : it->a)];
          const Eigen::Vector2d& mb = points_[static_cast<size_t>(flip ? it->a : it->b)];
          const Eigen::Vector2d dm = mb - ma;
          // The rigid motion taking (q_i, q_j) onto (m_a, m_b): the sensor's pose.
          const double psi = wrapPi(std::atan2(dm.y(), dm.x()) - std::atan2(dq.y(), dq.x()));
          const Eigen::Vector2d t = 0.5 * (ma + mb) - rotate(psi, 0.5 * (q[i] + q[j]));
          const Eigen::Vector3d sensor(t.x(), t.y(), psi);
          if (seen(sensor)) continue;
          Scored current = score(q, sigma, sensor);
          if (current.explained < options_.min_explained) continue;
          tried.push_back(sensor);
          // Refine on the explained observations and score again from the refined pose,
          // until the assignment settles (a two-point hypothesis may first take a wrong
          // reflector for a far observation).
          std::optional<TriangulationResult> refined;
          for (int round = 0; round < 4; ++round) {
            std::vector<MatchedObservation> matched;
            for (size_t k = 0; k < n; ++k) {
              if (current.index[k] < 0) continue;
              matched.push_back({points_[static_cast<size_t>(current.index[k])],
                                 observations[k].range_m, observations[k].bearing_rad});
            }
            refined = triangulate(matched, mount_, options_.range_sigma_fraction,
                                  options_.range_sigma_min_m, options_.bearing_sigma_rad);
            if (!refined) break;
            Scored next = score(q, sigma, sensorOf(refined->pose));
            const bool settled = next.index == current.index;
            current = std::move(next);
            if (settled) break;
          }
          if (!refined || refined->rms_normalized > options_.max_rms ||
              current.explained < options_.min_explained)
            continue;
          tried.push_back(sensorOf(refined->pose));
          const Scored& final_score = current;
          PoseCandidate c;
          c.pose = refined->pose;
          c.explained = final_score.explained;
          c.rms_normalized = refined->rms_normalized;
          c.ids.assign(n, -1);
          for (size_t k = 0; k < n; ++k) {
            if (final_score.index[k] >= 0)
              c.ids[k] = ids_[static_cast<size_t>(final_score.index[k])];
          }
          out.candidates.push_back(std::move(c));
        }
      }
    }
  }
  // Best first; then one per distinct pose.
  std::sort(out.candidates.begin(), out.candidates.end(),
            [](const PoseCandidate& a, const PoseCandidate& b) {
              return a.explained != b.explained ? a.explained > b.explained
                                                : a.rms_normalized < b.rms_normalized;
            });
  std::vector<PoseCandidate> distinct;
  for (auto& c : out.candidates) {
    bool duplicate = false;
    for (const auto& d : distinct) {
      duplicate =
          duplicate || ((d.pose.head<2>() - c.pose.head<2>()).norm() < options_.distinct_m &&
                        std::abs(wrapPi(d.pose(2) - c.pose(2))) < options_.distinct_rad);
    }
    if (!duplicate) distinct.push_back(std::move(c));
  }
  out.candidates = std::move(distinct);
  out.ambiguous =
      out.candidates.size() >= 2 && out.candidates[1].explained >= out.candidates[0].explained;
  return out;
}

}  // namespace nav_kalman
