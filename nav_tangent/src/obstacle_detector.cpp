#include "nav_tangent/obstacle_detector.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <nav_world/common.h>

namespace nav_tangent {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A laser fit whose radius (m) is within this of max_radius_m was held at the bound: the
/// cluster is not round (a wall or furniture), no track.
constexpr double kAtMaxRadiusM = 1e-6;
/// A track not seen by a scan can be missed only when its near surface is at least this
/// far (m) beyond the scan's range_min_m ...
constexpr double kMissMinRangeMarginM = 0.05;
/// ... and no further than this fraction (dimensionless) of the usable laser range
/// (min(range_max_m, laser_max_range_m)).
constexpr double kMissMaxRangeFraction = 0.9;
/// At most this many hits averaged into one laser constraint (sigma / 4): the hits of one
/// view share the robot's pose error (a few mm), which no averaging removes.
constexpr int kMaxMergedHits = 16;
/// A track whose hits were merged is refitted after this many such sightings (a robot
/// standing still adds no new views but still sharpens its circles).
constexpr int kRefitAfterMerges = 10;

using nav_world::wrapPi;

bool finitePose(const SensorPose& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("DetectorOptions: ") + what);
}

/// Half-width (rad) of the circle as seen from a point at `dist` from its centre.
double angularHalfWidth(double radius, double dist) {
  return dist > radius ? std::asin(radius / dist) : kPi;
}

}  // namespace

void validate(const DetectorOptions& o) {
  require(!o.has_room || (o.room_x_max_m > o.room_x_min_m && o.room_y_max_m > o.room_y_min_m),
          "the room must have x_max > x_min and y_max > y_min");
  require(o.wall_margin_m >= 0.0, "wall_margin_m must be >= 0");
  for (const auto& c : o.known_obstacles)
    require(c.center.allFinite() && c.radius > 0.0,
            "known obstacles need a finite centre and r > 0");
  require(o.cluster_gap_m > 0.0, "cluster_gap_m must be > 0");
  require(o.min_cluster_points >= 3, "min_cluster_points must be >= 3 (a circle needs three)");
  require(o.laser_max_range_m > 0.0, "laser_max_range_m must be > 0");
  require(o.laser_sigma_m > 0.0 && o.sonar_sigma_m > 0.0, "sensor sigmas must be > 0");
  require(o.min_radius_m > 0.0 && o.max_radius_m > o.min_radius_m,
          "radius bounds must satisfy 0 < min_radius_m < max_radius_m");
  require(o.prior_radius_m >= o.min_radius_m && o.prior_radius_m <= o.max_radius_m,
          "prior_radius_m must lie within the radius bounds");
  require(o.prior_radius_sigma_m > 0.0, "prior_radius_sigma_m must be > 0");
  require(o.association_gate_m > 0.0, "association_gate_m must be > 0");
  require(o.miss_tolerance_m > 0.0, "miss_tolerance_m must be > 0");
  require(o.confirm_hits >= 1, "confirm_hits must be >= 1");
  require(o.max_misses >= 1, "max_misses must be >= 1");
  require(o.tentative_timeout_s > 0.0, "tentative_timeout_s must be > 0");
  require(o.max_constraints >= 3, "max_constraints must be >= 3");
  require(o.min_view_spacing_m >= 0.0, "min_view_spacing_m must be >= 0");
  require(o.merge_distance_m >= 0.0, "merge_distance_m must be >= 0");
  require(o.min_sonar_baseline_m >= 0.0, "min_sonar_baseline_m must be >= 0");
  require(o.republish_change_m >= 0.0, "republish_change_m must be >= 0");
}

double Track::confidence(const DetectorOptions& o) const {
  const double seen = std::min(1.0, static_cast<double>(hits) / o.confirm_hits);
  const double kept = 1.0 - static_cast<double>(misses) / o.max_misses;
  return std::clamp(seen * kept, 0.0, 1.0);
}

std::optional<Circle> fitCircle(const std::vector<RangeConstraint>& data, const Circle& guess,
                                const DetectorOptions& o) {
  if (data.size() < 2) return std::nullopt;
  Eigen::Vector3d x(guess.center.x(), guess.center.y(),
                    std::clamp(guess.radius, o.min_radius_m, o.max_radius_m));
  const auto cost = [&](const Eigen::Vector3d& p) {
    double c = std::pow((p.z() - o.prior_radius_m) / o.prior_radius_sigma_m, 2);
    for (const auto& k : data) {
      const double e = ((Eigen::Vector2d(p.x(), p.y()) - k.point).norm() - k.range_m - p.z()) /
                       k.sigma_m * std::sqrt(static_cast<double>(k.hits));
      c += e * e;
    }
    return c;
  };
  double current = cost(x);
  double lambda = 1e-3;
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    const double wp = 1.0 / o.prior_radius_sigma_m;
    h(2, 2) += wp * wp;
    g(2) += wp * wp * (x.z() - o.prior_radius_m);
    for (const auto& k : data) {
      const Eigen::Vector2d d = Eigen::Vector2d(x.x(), x.y()) - k.point;
      const double dist = d.norm();
      if (dist < 1e-9) continue;  // no direction at the point itself
      const double w = std::sqrt(static_cast<double>(k.hits)) / k.sigma_m;
      const Eigen::Vector3d j(w * d.x() / dist, w * d.y() / dist, -w);
      const double e = w * (dist - k.range_m - x.z());
      h += j * j.transpose();
      g += j * e;
    }
    bool improved = false;
    while (lambda < 1e8) {
      Eigen::Matrix3d damped = h;
      damped.diagonal() += lambda * h.diagonal().cwiseMax(1e-9);
      Eigen::Vector3d step = damped.ldlt().solve(-g);
      if (!step.allFinite()) return std::nullopt;
      Eigen::Vector3d next = x + step;
      next.z() = std::clamp(next.z(), o.min_radius_m, o.max_radius_m);
      const double c = cost(next);
      if (c < current) {
        const double gain = current - c;
        x = next;
        current = c;
        lambda = std::max(1e-7, lambda * 0.3);
        improved = true;
        if (gain < 1e-10 * (1.0 + current)) iteration = 50;  // converged
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) break;
  }
  if (!x.allFinite()) return std::nullopt;
  return Circle{Eigen::Vector2d(x.x(), x.y()), x.z()};
}

ObstacleDetector::ObstacleDetector(const DetectorOptions& options) : options_(options) {
  validate(options_);
}

bool ObstacleDetector::inRoomInterior(const Eigen::Vector2d& p) const {
  if (!options_.has_room) return true;
  const double m = options_.wall_margin_m;
  return p.x() > options_.room_x_min_m + m && p.x() < options_.room_x_max_m - m &&
         p.y() > options_.room_y_min_m + m && p.y() < options_.room_y_max_m - m;
}

bool ObstacleDetector::onKnownObstacle(const Eigen::Vector2d& p) const {
  for (const auto& c : options_.known_obstacles)
    if ((p - c.center).norm() < c.radius + options_.wall_margin_m) return true;
  return false;
}

double ObstacleDetector::wallRangeInCone(const Eigen::Vector2d& from, double axis,
                                         double half_fov) const {
  if (!options_.has_room) return kInf;
  // The walls are straight: the nearest wall point inside the cone is on one of a fan of
  // rays (exact at the cone's edges and where a wall's foot point lies inside it).
  double best = kInf;
  const auto ray = [&](double angle) {
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    double r = kInf;
    if (u.x() > 1e-12) r = std::min(r, (options_.room_x_max_m - from.x()) / u.x());
    if (u.x() < -1e-12) r = std::min(r, (options_.room_x_min_m - from.x()) / u.x());
    if (u.y() > 1e-12) r = std::min(r, (options_.room_y_max_m - from.y()) / u.y());
    if (u.y() < -1e-12) r = std::min(r, (options_.room_y_min_m - from.y()) / u.y());
    best = std::min(best, r);
  };
  constexpr int kRays = 8;
  for (int i = -kRays; i <= kRays; ++i) ray(axis + half_fov * i / kRays);
  // Foot points of the four walls, where they fall inside the cone.
  const double feet[4] = {0.0, kPi, kPi / 2, -kPi / 2};
  for (double a : feet)
    if (std::abs(wrapPi(a - axis)) <= half_fov) ray(a);
  return best;
}

std::vector<const Track*> ObstacleDetector::obstacles() const {
  std::vector<const Track*> out;
  for (const auto& t : tracks_)
    if (t.confirmed) out.push_back(&t);
  return out;
}

bool ObstacleDetector::takeChanged() {
  std::vector<Circle> circles;
  std::vector<std::uint32_t> ids;
  for (const auto* t : obstacles()) {
    circles.push_back(t->circle);
    ids.push_back(t->id);
  }
  bool changed = ids != published_ids_;
  for (size_t i = 0; !changed && i < circles.size(); ++i) {
    changed = (circles[i].center - published_[i].center).norm() > options_.republish_change_m ||
              std::abs(circles[i].radius - published_[i].radius) > options_.republish_change_m;
  }
  if (changed) {
    published_ = std::move(circles);
    published_ids_ = std::move(ids);
  }
  return changed;
}

void ObstacleDetector::refit(Track& track) const {
  const std::vector<RangeConstraint> data(track.constraints.begin(), track.constraints.end());
  if (const auto fit = fitCircle(data, track.circle, options_)) track.circle = *fit;
}

void ObstacleDetector::addSighting(Track& track, const std::vector<RangeConstraint>& data,
                                   double stamp, bool laser, const Eigen::Vector2d& view) {
  ++track.hits;
  track.misses = 0;
  track.last_seen_s = stamp;
  track.from_laser = track.from_laser || laser;
  if (!laser) {
    if (track.sonar_views == 0) track.first_sonar_view = view;
    ++track.sonar_views;
    track.sonar_baseline_m =
        std::max(track.sonar_baseline_m, (view - track.first_sonar_view).norm());
  }
  // Sightings from (almost) the same place add little but would crowd out the views from
  // elsewhere: keep a new view's data only once the sensor has moved.
  const bool new_view = track.constraints.size() < 3 * data.size() + 20 ||
                        (view - track.last_view).norm() >= options_.min_view_spacing_m;
  if (new_view) {
    track.last_view = view;
    for (const auto& c : data) track.constraints.push_back(c);
    while (track.constraints.size() > options_.max_constraints) track.constraints.pop_front();
    refit(track);
    track.merged_sightings = 0;
  } else if (laser && mergeHits(track, data) && ++track.merged_sightings >= kRefitAfterMerges) {
    refit(track);
    track.merged_sightings = 0;
  }
  const bool baseline_ok =
      track.from_laser || track.sonar_baseline_m >= options_.min_sonar_baseline_m;
  if (track.hits >= options_.confirm_hits && baseline_ok) track.confirmed = true;
}

bool ObstacleDetector::mergeHits(Track& track, const std::vector<RangeConstraint>& data) const {
  if (!(options_.merge_distance_m > 0.0)) return false;
  bool merged = false;
  for (const auto& hit : data) {
    RangeConstraint* nearest = nullptr;
    double best = options_.merge_distance_m * options_.merge_distance_m;
    for (auto& c : track.constraints) {
      // laser constraints only (a sonar one has a range); the same sigma, not yet full
      if (c.range_m != 0.0 || c.sigma_m != hit.sigma_m || c.hits >= kMaxMergedHits) continue;
      const double d = (c.point - hit.point).squaredNorm();
      if (d < best) {
        best = d;
        nearest = &c;
      }
    }
    if (nearest == nullptr) continue;
    const double n = nearest->hits;
    nearest->point = (n * nearest->point + hit.point) / (n + 1.0);
    ++nearest->hits;
    merged = true;
  }
  return merged;
}

Track* ObstacleDetector::associateCluster(const std::vector<Eigen::Vector2d>& points) {
  Track* best = nullptr;
  double best_residual = options_.association_gate_m;
  for (auto& t : tracks_) {
    double sum = 0.0;
    for (const auto& p : points) sum += std::abs((p - t.circle.center).norm() - t.circle.radius);
    const double mean = sum / static_cast<double>(points.size());
    if (mean < best_residual) {
      best_residual = mean;
      best = &t;
    }
  }
  return best;
}

bool ObstacleDetector::addScan(const LaserScanInput& scan) {
  if (!finitePose(scan.sensor) || !std::isfinite(scan.stamp_s) ||
      !(scan.angle_increment_rad > 0.0) || !std::isfinite(scan.angle_min_rad) ||
      !(scan.range_max_m > scan.range_min_m)) {
    ++stats_.bad_inputs;
    return false;
  }
  ++stats_.scans;
  const Eigen::Vector2d origin(scan.sensor.x, scan.sensor.y);
  const double max_range = std::min(scan.range_max_m, options_.laser_max_range_m);
  // (1) The hits inside the room, in clusters of neighbours.
  const auto clusters = clusterScan(scan, origin, max_range);
  // (2) Each cluster joins the track whose circle it lies on, or (3) starts a new one;
  // seen[k]: track k got a sighting from this scan (one entry per track throughout).
  std::vector<bool> seen(tracks_.size(), false);
  for (const auto& points : clusters) {
    ++stats_.clusters;
    std::vector<RangeConstraint> data;
    data.reserve(points.size());
    for (const auto& p : points) data.push_back({p, 0.0, options_.laser_sigma_m});
    if (Track* t = associateCluster(points)) {
      seen[static_cast<size_t>(t - tracks_.data())] = true;
      addSighting(*t, data, scan.stamp_s, true, origin);
    } else if (startLaserTrack(points, data, scan.stamp_s, origin)) {
      seen.push_back(true);
    }
  }
  // (4) The tracks not seen that a beam went past: a miss each.
  countMisses(scan, origin, max_range, seen);
  prune(scan.stamp_s);
  return true;
}

std::vector<std::vector<Eigen::Vector2d>> ObstacleDetector::clusterScan(
    const LaserScanInput& scan, const Eigen::Vector2d& origin, double max_range_m) {
  const auto beam_angle = [&](size_t i) {
    return scan.sensor.yaw + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
  };
  std::vector<std::vector<Eigen::Vector2d>> clusters;
  std::vector<Eigen::Vector2d> current;
  const auto close = [&] {
    if (static_cast<int>(current.size()) >= options_.min_cluster_points)
      clusters.push_back(current);
    current.clear();
  };
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min_m || r > max_range_m) {
      close();
      continue;
    }
    const double a = beam_angle(i);
    const Eigen::Vector2d p = origin + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    if (!inRoomInterior(p) || onKnownObstacle(p)) {
      ++stats_.wall_hits;
      close();
      continue;
    }
    if (!current.empty() && (p - current.back()).norm() > options_.cluster_gap_m) close();
    current.push_back(p);
  }
  close();
  return clusters;
}

bool ObstacleDetector::startLaserTrack(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<RangeConstraint>& data, double stamp,
                                       const Eigen::Vector2d& origin) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  // The initial circle: radius half the arc's chord (clamped to the bounds), the centre
  // beyond the arc's mean point, seen from the sensor.
  const double chord = (points.back() - points.front()).norm();
  const double rho = std::clamp(0.5 * chord, options_.min_radius_m, options_.max_radius_m);
  const Eigen::Vector2d away = (mean - origin).normalized();
  const auto fit = fitCircle(data, Circle{mean + rho * away, rho}, options_);
  if (!fit || fit->radius >= options_.max_radius_m - kAtMaxRadiusM ||
      (fit->center - origin).norm() <= (mean - origin).norm()) {
    ++stats_.rejected_fits;  // not round, too big (a wall or furniture), or a concave arc
    return false;
  }
  startTrack(*fit, data, stamp, true, origin);
  return true;
}

void ObstacleDetector::startTrack(const Circle& circle, const std::vector<RangeConstraint>& data,
                                  double stamp, bool laser, const Eigen::Vector2d& view) {
  Track t;
  t.id = next_id_++;
  t.circle = circle;
  t.last_view = view;
  tracks_.push_back(std::move(t));
  ++stats_.tracks_created;
  addSighting(tracks_.back(), data, stamp, laser, view);
}

void ObstacleDetector::countMisses(const LaserScanInput& scan, const Eigen::Vector2d& origin,
                                   double max_range_m, const std::vector<bool>& seen) {
  // A miss: the beam towards a track's near surface went on past it.
  for (size_t k = 0; k < tracks_.size(); ++k) {
    if (seen[k]) continue;
    Track& t = tracks_[k];
    const Eigen::Vector2d d = t.circle.center - origin;
    const double near = d.norm() - t.circle.radius;
    if (near < scan.range_min_m + kMissMinRangeMarginM ||
        near > kMissMaxRangeFraction * max_range_m)
      continue;
    const double bearing = wrapPi(std::atan2(d.y(), d.x()) - scan.sensor.yaw - scan.angle_min_rad);
    const double beam = (bearing < 0 ? bearing + kTwoPi : bearing) / scan.angle_increment_rad;
    const long i = std::lround(beam);
    if (i < 0 || static_cast<size_t>(i) >= scan.ranges.size()) continue;
    const double r = scan.ranges[static_cast<size_t>(i)];
    if (std::isnan(r) || r == -kInf) continue;  // no information
    if (r == kInf || r > near + options_.miss_tolerance_m) ++t.misses;
  }
}

bool ObstacleDetector::addSonar(const SonarInput& s) {
  if (!finitePose(s.sensor) || !std::isfinite(s.stamp_s) || !(s.fov_rad > 0.0) ||
      !(s.fov_rad < kPi) || !(s.max_range_m > s.min_range_m) || std::isnan(s.range_m)) {
    ++stats_.bad_inputs;
    return false;
  }
  ++stats_.sonar_readings;
  if (s.range_m == -kInf) return true;  // something closer than min range: no geometry
  const Eigen::Vector2d origin(s.sensor.x, s.sensor.y);
  const double half = 0.5 * s.fov_rad;
  const bool echo =
      std::isfinite(s.range_m) && s.range_m >= s.min_range_m && s.range_m <= s.max_range_m;
  const double free_to = echo ? s.range_m : s.max_range_m;
  bool wall =
      echo && s.range_m >= wallRangeInCone(origin, s.sensor.yaw, half) - options_.wall_margin_m;
  for (const auto& c : options_.known_obstacles) {  // an echo off a known obstacle
    const Eigen::Vector2d d = c.center - origin;
    const double off = std::abs(wrapPi(std::atan2(d.y(), d.x()) - s.sensor.yaw));
    if (echo && off <= half + angularHalfWidth(c.radius, d.norm()) &&
        s.range_m >= d.norm() - c.radius - options_.wall_margin_m)
      wall = true;
  }

  Track* best = nullptr;
  double best_error = 2.0 * options_.association_gate_m;
  for (auto& t : tracks_) {
    const Eigen::Vector2d d = t.circle.center - origin;
    const double dist = d.norm();
    const double off = std::abs(wrapPi(std::atan2(d.y(), d.x()) - s.sensor.yaw));
    const double near = dist - t.circle.radius;
    if (echo && !wall && off <= half + angularHalfWidth(t.circle.radius, dist)) {
      const double error = std::abs(near - s.range_m);
      if (error < best_error) {
        best_error = error;
        best = &t;
      }
    }
  }
  for (auto& t : tracks_) {
    if (&t == best) continue;
    const Eigen::Vector2d d = t.circle.center - origin;
    const double near = d.norm() - t.circle.radius;
    const double off = std::abs(wrapPi(std::atan2(d.y(), d.x()) - s.sensor.yaw));
    // Well inside the cone and nearer than the echo (or than max range): it would have
    // answered first.
    if (off <= half && near > s.min_range_m && near < free_to - options_.miss_tolerance_m)
      ++t.misses;
  }
  const std::vector<RangeConstraint> data{{origin, s.range_m, options_.sonar_sigma_m}};
  if (best != nullptr) {
    addSighting(*best, data, s.stamp_s, false, origin);
  } else if (echo && !wall) {
    const double rho = options_.prior_radius_m;
    const Eigen::Vector2d axis(std::cos(s.sensor.yaw), std::sin(s.sensor.yaw));
    const Eigen::Vector2d center = origin + (s.range_m + rho) * axis;
    if (inRoomInterior(center)) startTrack(Circle{center, rho}, data, s.stamp_s, false, origin);
  }
  prune(s.stamp_s);
  return true;
}

void ObstacleDetector::prune(double stamp) {
  // Two tracks on one obstacle (e.g. a sonar echo before the laser saw it): merge into
  // the older one.
  for (size_t i = 0; i < tracks_.size(); ++i) {
    for (size_t j = i + 1; j < tracks_.size();) {
      Track& a = tracks_[i];
      Track& b = tracks_[j];
      if ((a.circle.center - b.circle.center).norm() < std::max(a.circle.radius, b.circle.radius)) {
        for (const auto& c : b.constraints) a.constraints.push_back(c);
        while (a.constraints.size() > options_.max_constraints) a.constraints.pop_front();
        a.hits += b.hits;
        a.misses = std::min(a.misses, b.misses);
        a.from_laser = a.from_laser || b.from_laser;
        a.sonar_baseline_m = std::max(a.sonar_baseline_m, b.sonar_baseline_m);
        a.last_seen_s = std::max(a.last_seen_s, b.last_seen_s);
        if (!a.from_laser && b.from_laser) a.circle = b.circle;
        refit(a);
        if (!a.confirmed && (b.confirmed || a.hits >= options_.confirm_hits) &&
            (a.from_laser || a.sonar_baseline_m >= options_.min_sonar_baseline_m)) {
          a.confirmed = true;
        }
        tracks_.erase(tracks_.begin() + static_cast<long>(j));
      } else {
        ++j;
      }
    }
  }
  const auto gone = [&](const Track& t) {
    return t.misses >= options_.max_misses ||
           (!t.confirmed && stamp - t.last_seen_s > options_.tentative_timeout_s);
  };
  const auto before = tracks_.size();
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(), gone), tracks_.end());
  stats_.tracks_forgotten += static_cast<long>(before - tracks_.size());
}

}  // namespace nav_tangent
