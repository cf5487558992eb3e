// The reflector map's health (map_health.h).
#include "nav_kalman/map_health.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <utility>

#include <nav_world/common.h>

namespace nav_kalman {

void MapHealthOptions::validate() const {
  auto check = [](bool ok, const char* what) {
    if (!ok) throw nav_world::ConfigError(std::string("map health: ") + what);
  };
  check(std::isfinite(near_radius_m) && near_radius_m > 0.0, "near_radius_m must be > 0");
  check(std::isfinite(window_s) && window_s > 0.0, "window_s must be > 0");
  check(std::isfinite(moved_m) && moved_m > 0.0, "moved_m must be > 0");
  check(std::isfinite(moved_chi2) && moved_chi2 > 0.0, "moved_chi2 must be > 0");
  check(min_observations >= 1, "min_observations must be >= 1");
  check(std::isfinite(missing_after_s) && missing_after_s > 0.0, "missing_after_s must be > 0");
  check(std::isfinite(max_range_m) && max_range_m > 0.0, "max_range_m must be > 0");
}

MapHealth::MapHealth(MapHealthOptions options, std::map<int, Eigen::Vector2d> map)
    : options_(options), map_(std::move(map)) {
  options_.validate();
  for (const auto& [id, p] : map_) {
    ReflectorHealth h;
    h.id = id;
    health_[id] = h;
  }
}

void MapHealth::decay(Stats* s, double t) const {
  const double f = std::exp(-std::max(0.0, t - s->t) / options_.window_s);
  s->info *= f;
  s->eta *= f;
  s->count *= f;
  s->t = t;
}

void MapHealth::decay(Cell* c, double t) const {
  const double f = std::exp(-std::max(0.0, t - c->t) / options_.window_s);
  c->sum *= f;
  c->count *= f;
  c->t = t;
}

void MapHealth::addScan(double t_s, const Eigen::Vector3d& robot, const Eigen::Matrix3d& pose_cov,
                        const Eigen::Vector2d& sensor,
                        const std::vector<PlacedObservation>& observations) {
  if (first_t_ < 0.0) first_t_ = t_s;
  now_ = t_s;
  const double r2 = options_.near_radius_m * options_.near_radius_m;
  const double cell = options_.near_radius_m / 3.0;
  std::map<int, bool> seen;
  for (const auto& o : observations) {
    int nearest = -1;
    double best = r2;
    for (const auto& [id, p] : map_) {
      const double d2 = (o.position - p).squaredNorm();
      if (d2 < best) {
        best = d2;
        nearest = id;
      }
    }
    if (nearest < 0) {
      const std::pair<long, long> key(std::lround(o.position.x() / cell),
                                      std::lround(o.position.y() / cell));
      Cell& c = cells_[key];
      decay(&c, t_s);
      c.sum += o.position;
      c.count += 1.0;
      continue;
    }
    seen[nearest] = true;
    Stats& s = stats_[nearest];
    decay(&s, t_s);
    const Eigen::Matrix2d w = o.covariance.inverse();
    s.info += w;
    s.eta += w * (o.position - map_.at(nearest));
    s.count += 1.0;
  }
  // Cells decayed to nothing go.
  for (auto it = cells_.begin(); it != cells_.end();) {
    decay(&it->second, t_s);
    it = it->second.count < 0.05 ? cells_.erase(it) : std::next(it);
  }
  // Verdicts. The offset's sigma: the placements' (which shrinks with their number) and
  // the pose's, once (every placement of the window shares it).
  std::map<int, bool> candidate;
  int with_enough = 0;
  for (auto& [id, h] : health_) {
    Stats& s = stats_[id];
    decay(&s, t_s);
    if (seen.count(id)) h.last_seen_t = t_s;
    h.observations = s.count;
    if (s.count > 0.5 && std::abs(s.info.determinant()) > 0.0) {
      const Eigen::Matrix2d placements = s.info.inverse();
      h.offset = placements * s.eta;
      const Eigen::Vector2d arm = map_.at(id) - robot.head<2>();
      const Eigen::Vector2d lever(-arm.y(), arm.x());  // d(placement)/d(heading)
      const Eigen::Matrix2d pose =
          pose_cov.topLeftCorner<2, 2>() + lever * lever.transpose() * pose_cov(2, 2);
      h.offset_chi2 = h.offset.dot((placements + pose).inverse() * h.offset);
    }
    const bool enough = s.count >= options_.min_observations;
    with_enough += enough;
    candidate[id] =
        enough && h.offset.norm() > options_.moved_m && h.offset_chi2 > options_.moved_chi2;
    if (h.moved && enough && h.offset.norm() < 0.5 * options_.moved_m) h.moved = false;
  }
  // One reflector off is the map; most of them off at once is the pose (a bias of the
  // estimate shared by every placement): then none is marked.
  int candidates = 0;
  for (const auto& [id, c] : candidate) candidates += c;
  const bool the_map = candidates <= std::max(1, with_enough / 3);
  for (auto& [id, h] : health_) {
    if (the_map && candidate[id] && !h.moved) {
      h.moved = true;
      h.moved_since_t = t_s;
    }
    // Missing: expected (within range) but unseen for missing_after_s, timed from when it
    // came into range (or from the first scan).
    const bool expected = (map_.at(id) - sensor).norm() <= options_.max_range_m;
    if (!expected)
      h.expected_since_t = -1.0;
    else if (h.expected_since_t < 0.0)
      h.expected_since_t = t_s;
    const double since = std::max({h.last_seen_t, h.expected_since_t, first_t_});
    const bool missing = expected && t_s - since > options_.missing_after_s;
    const ReflectorHealth::State state = missing   ? ReflectorHealth::State::kMissing
                                         : h.moved ? ReflectorHealth::State::kMoved
                                                   : ReflectorHealth::State::kOk;
    if (state != h.state) h.state_since_t = t_s;
    h.state = state;
  }
}

bool MapHealth::excluded(int id) const {
  // Moved (also while out of sight: it is not back until its offset says so), and never
  // so many that fewer than three reflectors are left.
  const auto it = health_.find(id);
  if (it == health_.end() || !it->second.moved) return false;
  int moved = 0;
  for (const auto& [other, h] : health_) moved += h.moved;
  return static_cast<int>(health_.size()) - moved >= 3;
}

std::vector<UnmappedReflector> MapHealth::unmapped() const {
  // A cell with its eight neighbours; the densest of a group only.
  std::vector<UnmappedReflector> out;
  for (const auto& [key, c] : cells_) {
    double total = 0.0, own = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    bool densest = true;
    const double f_own = std::exp(-std::max(0.0, now_ - c.t) / options_.window_s);
    own = c.count * f_own;
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find({key.first + dx, key.second + dy});
        if (it == cells_.end()) continue;
        const double f = std::exp(-std::max(0.0, now_ - it->second.t) / options_.window_s);
        total += it->second.count * f;
        sum += it->second.sum * f;
        if ((dx || dy) && it->second.count * f > own) densest = false;
      }
    }
    if (densest && total >= options_.min_observations && total > 0.0)
      out.push_back({sum / total, total});
  }
  return out;
}

std::vector<std::string> MapHealth::problems(double now_s) const {
  std::vector<std::string> out;
  char buf[200];
  for (const auto& [id, h] : health_) {
    if (h.state == ReflectorHealth::State::kMoved) {
      std::snprintf(
          buf, sizeof buf,
          "reflector %d moved %.3f m (dx %+.3f, dy %+.3f) since %.1f s: left out of the fix", id,
          h.offset.norm(), h.offset.x(), h.offset.y(), h.state_since_t);
      out.emplace_back(buf);
    } else if (h.state == ReflectorHealth::State::kMissing) {
      const double since = std::max({h.last_seen_t, h.expected_since_t, first_t_});
      std::snprintf(buf, sizeof buf,
                    "reflector %d not seen for %.1f s where it should be (covered or gone)%s", id,
                    now_s - since, h.moved ? "; moved before: left out of the fix" : "");
      out.emplace_back(buf);
    }
  }
  for (const auto& u : unmapped()) {
    std::snprintf(buf, sizeof buf, "an unmapped reflector at (%.3f, %.3f), seen %.0f times lately",
                  u.position.x(), u.position.y(), u.observations);
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace nav_kalman
