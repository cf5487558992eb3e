// The reflector map's health (map_health.h).
#include "nav_kalman/map_health.h"

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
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

void MapHealth::addScan(double t_s, const Eigen::Vector2d& sensor,
                        const std::vector<PlacedObservation>& observations) {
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
  // Verdicts.
  for (auto& entry : health_) {
    const int id = entry.first;
    ReflectorHealth& h = entry.second;  // (a lambda below uses it: no structured binding)
    Stats& s = stats_[id];
    decay(&s, t_s);
    if (seen.count(id)) h.last_seen_t = t_s;
    h.observations = s.count;
    if (s.count > 0.5 && std::abs(s.info.determinant()) > 0.0) {
      h.offset = s.info.inverse() * s.eta;
      h.offset_chi2 = h.offset.dot(s.info * h.offset);
    }
    const bool expected = (map_.at(id) - sensor).norm() <= options_.max_range_m;
    const double unseen_s = h.last_seen_t < 0.0 ? HUGE_VAL : t_s - h.last_seen_t;
    auto set = [&](ReflectorHealth::State state) {
      if (h.state != state) h.state_since_t = t_s;
      h.state = state;
    };
    const bool enough = s.count >= options_.min_observations;
    if (expected && unseen_s > options_.missing_after_s && h.last_seen_t >= 0.0) {
      set(ReflectorHealth::State::kMissing);
    } else if (h.state == ReflectorHealth::State::kMoved) {
      if (enough && h.offset.norm() < 0.5 * options_.moved_m) set(ReflectorHealth::State::kOk);
    } else if (enough && h.offset.norm() > options_.moved_m &&
               h.offset_chi2 > options_.moved_chi2) {
      set(ReflectorHealth::State::kMoved);
    } else if (h.state == ReflectorHealth::State::kMissing && seen.count(id)) {
      set(ReflectorHealth::State::kOk);
    }
  }
}

bool MapHealth::excluded(int id) const {
  const auto it = health_.find(id);
  return it != health_.end() && it->second.state == ReflectorHealth::State::kMoved;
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
      std::snprintf(buf, sizeof buf,
                    "reflector %d not seen for %.1f s where it should be (covered or gone)", id,
                    now_s - h.last_seen_t);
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
