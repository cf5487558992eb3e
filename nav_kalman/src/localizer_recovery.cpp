// The localizer's start-up and recovery (steps 4 to 7 of Localizer::process): a run of
// scans whose observations the filter mostly rejected, or any scan before the first pose,
// is moved by odometry to one instant and triangulated (labelled reflectors) or matched
// against the map (unlabelled: ConstellationMatcher); a pose that the evidence supports
// re-initialises the filter. The filter itself: localizer.cpp.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "nav_kalman/localizer.h"
#include "nav_kalman/triangulation.h"

namespace nav_kalman {
namespace {

/// Pose b expressed in frame a (both x, y, yaw in the same frame).
Eigen::Vector3d between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a(2)), s = std::sin(a(2));
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), wrapPi(b(2) - a(2))};
}

}  // namespace

std::vector<Localizer::MovedObservation> Localizer::movedObservations(long scan, double t_r) const {
  std::vector<MovedObservation> moved;
  const auto& m = options_.mount;
  auto wheel_angles = [&](double t) {
    double l, r, vl, vr;
    wheelsAt(t, &l, &r, &vl, &vr);
    return Eigen::Vector2d(l, r);
  };
  const Eigen::Vector2d wheels_r = wheel_angles(t_r);
  for (const auto& e : events_) {
    if (e.kind != Event::Kind::kReflector || e.scan != scan) continue;
    // Base pose at t_i relative to t_r from the wheels (one midpoint step, backwards).
    const Eigen::Vector2d d = options_.wheel_radius_m * (wheel_angles(e.t) - wheels_r);
    const double ds = 0.5 * (d(0) + d(1)), dth = (d(1) - d(0)) / options_.wheel_base_m;
    const Eigen::Vector3d rel(ds * std::cos(0.5 * dth), ds * std::sin(0.5 * dth), dth);
    // The reflector in base_link at t_r, then as range/bearing from the sensor at t_r.
    const double a = m.yaw_rad + e.bearing;
    const Eigen::Vector2d in_base_i(m.x_m + e.range * std::cos(a), m.y_m + e.range * std::sin(a));
    const double c = std::cos(rel(2)), s = std::sin(rel(2));
    MovedObservation o;
    o.in_base_r = rel.head<2>() + Eigen::Vector2d(c * in_base_i.x() - s * in_base_i.y(),
                                                  s * in_base_i.x() + c * in_base_i.y());
    const Eigen::Vector3d in_sensor =
        between(Eigen::Vector3d(m.x_m, m.y_m, m.yaw_rad),
                Eigen::Vector3d(o.in_base_r.x(), o.in_base_r.y(), 0.0));
    o.at_r.range_m = in_sensor.head<2>().norm();
    o.at_r.bearing_rad = std::atan2(in_sensor.y(), in_sensor.x());
    o.id = e.id;
    moved.push_back(o);
  }
  return moved;
}

std::vector<MatchedObservation> Localizer::labelledAt(long scan, double t_r) const {
  std::vector<MatchedObservation> matched;
  for (const auto& o : movedObservations(scan, t_r)) {
    const auto it = options_.reflectors.find(o.id);
    if (it == options_.reflectors.end()) continue;
    matched.push_back({it->second, o.at_r.range_m, o.at_r.bearing_rad});
  }
  return matched;
}

bool Localizer::hasUnlabelled(long scan) const {
  return std::any_of(events_.begin(), events_.end(), [&](const Event& e) {
    return e.kind == Event::Kind::kReflector && e.scan == scan && e.id < 0;
  });
}

std::vector<RangeBearing> Localizer::constellationAt(long scan, double t_r) const {
  // While ambiguous, the scans since (motion shows other reflectors, or the same ones
  // from elsewhere), as long as odometry carries them to t_r well: up to 1 s back.
  constexpr double kWindowS = 1.0;
  std::vector<MovedObservation> all;
  for (const auto& [number, outcome] : scans_) {
    const bool wanted =
        number == scan || (ambiguous_since_scan_ >= 0 && number >= ambiguous_since_scan_ &&
                           number < scan && outcome.first_t >= t_r - kWindowS);
    if (!wanted) continue;
    const auto moved = movedObservations(number, t_r);
    all.insert(all.end(), moved.begin(), moved.end());
  }
  // One per reflector: of observations closer together than their noise, the nearer one.
  std::sort(all.begin(), all.end(), [](const MovedObservation& a, const MovedObservation& b) {
    return a.at_r.range_m < b.at_r.range_m;
  });
  std::vector<RangeBearing> out;
  std::vector<Eigen::Vector2d> kept;
  for (const auto& o : all) {
    const double sigma =
        std::max(options_.range_sigma_fraction * o.at_r.range_m, options_.range_sigma_min_m);
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Eigen::Vector2d& k) {
      return (k - o.in_base_r).norm() < 3.0 * sigma;
    });
    if (duplicate) continue;
    kept.push_back(o.in_base_r);
    out.push_back(o.at_r);
  }
  return out;
}

void Localizer::checkRecovery() {
  // (4) Scans whose every observation has been processed, in order: a run of
  //     recovery_scans failing ones (most observations rejected), or no pose at all,
  //     re-initialises by triangulation from the newest, so that a large disturbance
  //     can never lock the filter out. While the pose is unconfirmed, every new scan is
  //     matched too, to confirm it or to follow a better one.
  int streak = 0, candidate_streak = 0;
  long candidate = -1;
  double newest_t = -1e18;
  for (auto& [number, outcome] : scans_) {
    if (outcome.last_t > time_) break;
    const bool failing = outcome.failed >= 2 && outcome.failed > outcome.accepted;
    streak = failing ? streak + 1 : 0;
    newest_t = outcome.last_t;
    if (number > last_checked_scan_ &&
        (!initialized_ || streak >= options_.recovery_scans || unconfirmed_)) {
      candidate = number;
      candidate_streak = streak;
    }
  }
  // Lost: the newest scan (since the last re-initialisation) disagrees with the estimate.
  lost_ = initialized_ && streak > 0 && newest_t > reinitialised_t_;
  if (candidate < 0) return;
  last_checked_scan_ = candidate;
  const ScanOutcome outcome = scans_[candidate];
  const bool recovering = !initialized_ || candidate_streak >= options_.recovery_scans;
  const double t_r = outcome.last_t;
  // The estimate at t_r (before any re-initialisation there).
  std::optional<Eigen::Vector3d> estimate;
  if (initialized_) {
    auto before = std::upper_bound(snapshots_.begin(), snapshots_.end(), t_r,
                                   [](double t, const Snapshot& s) { return t < s.t; });
    if (before != snapshots_.begin()) --before;
    estimate = before->x.head<3>();
  }
  auto near = [&](const Eigen::Vector3d& pose, double m, double rad) {
    return estimate && (pose.head<2>() - estimate->head<2>()).norm() <= m &&
           std::abs(wrapPi(pose(2) - (*estimate)(2))) <= rad;
  };

  // (5) The scan's observations, each moved by odometry to the scan's last instant t_r.
  //     Labelled: triangulation. Unlabelled: the constellation matched against the map,
  //     without the estimate (which may be the thing that is wrong); several poses that
  //     explain it equally are reported, and the filter waits for more scans, unless it
  //     lost track and exactly one of them is near the estimate (recovery_prior_m).
  std::optional<TriangulationResult> result;
  size_t used = 0;
  bool prior_resolved = false;
  if (hasUnlabelled(candidate)) {
    ++stats_.global_matches;
    const GlobalMatch g = matcher_.match(constellationAt(candidate, t_r));
    if (!recovering) {
      // Unconfirmed and tracking: a unique match near the estimate confirms it; a unique
      // match elsewhere explains the reflectors better and is followed (below).
      if (!g.unique()) return;
      const auto& best = g.candidates.front();
      if (near(best.pose, matcher_.options().distinct_m, matcher_.options().distinct_rad)) {
        unconfirmed_ = false;
        ambiguous_since_scan_ = -1;
        stats_.ambiguous_candidates.clear();
        ++stats_.confirmed;
        return;
      }
    }
    std::optional<PoseCandidate> chosen;
    if (g.ambiguous) {
      if (ambiguous_since_scan_ < 0) ambiguous_since_scan_ = candidate;
      stats_.ambiguous_candidates.clear();
      const int best = g.candidates.front().explained;
      const auto equal = std::count_if(g.candidates.begin(), g.candidates.end(),
                                       [&](const PoseCandidate& c) { return c.explained == best; });
      std::vector<const PoseCandidate*> close;
      for (const auto& c : g.candidates) {
        if (c.explained == best &&
            near(c.pose, options_.recovery_prior_m, options_.recovery_prior_rad))
          close.push_back(&c);
      }
      std::ostringstream text;
      text << "KALMAN_AMBIGUOUS_POSE: " << equal << " poses explain the reflectors equally well ("
           << best << " each):";
      for (size_t k = 0; k < g.candidates.size() && k < 4; ++k) {
        const auto& p = g.candidates[k];
        if (p.explained < best) break;
        stats_.ambiguous_candidates.push_back(p.pose);
        text << " (" << p.pose.x() << ", " << p.pose.y() << ", " << p.pose(2) << ")";
      }
      if (close.size() == 1 && estimate) {
        chosen = *close.front();
        text << "; took the one " << (chosen->pose.head<2>() - estimate->head<2>()).norm()
             << " m from the estimate, unconfirmed until a scan singles it out";
        problem(&stats_.ambiguous_poses, text.str());
        ++stats_.prior_resolved;
        prior_resolved = true;
      } else {
        text << "; waiting for more scans";
        problem(&stats_.ambiguous_poses, text.str());
        return;
      }
    } else if (g.unique()) {
      chosen = g.candidates.front();
    }
    if (!chosen) return;
    result = TriangulationResult{chosen->pose, chosen->rms_normalized};
    used = static_cast<size_t>(chosen->explained);
  } else {
    if (!recovering) return;
    const std::vector<MatchedObservation> matched = labelledAt(candidate, t_r);
    result = triangulate(matched, options_.mount, options_.range_sigma_fraction,
                         options_.range_sigma_min_m, options_.bearing_sigma_rad);
    used = matched.size();
  }
  if (!result || result->rms_normalized > options_.triangulation_max_rms) return;
  if (!prior_resolved) {
    ambiguous_since_scan_ = -1;
    stats_.ambiguous_candidates.clear();
  }
  // (6) Slip or a kidnapped robot turns the heading too; a glitch of the NAV200 data (a
  //     reflection, an offset) moves only the position. A recovery that keeps the heading
  //     waits for recovery_scans_translation failing scans, so that a short glitch is
  //     bridged by odometry instead of followed.
  double disagreement_m = 0.0;
  if (estimate) {
    const bool heading_kept =
        std::abs(wrapPi(result->pose(2) - (*estimate)(2))) < options_.recovery_heading_rad;
    if (recovering && heading_kept && candidate_streak < options_.recovery_scans_translation)
      return;
    disagreement_m = (result->pose.head<2>() - estimate->head<2>()).norm();
  }
  unconfirmed_ = prior_resolved;
  Event reset;
  reset.kind = Event::Kind::kReset;
  reset.t = t_r;
  reset.pose = result->pose;
  reset.covariance =
      Eigen::Vector3d(options_.reset_sigma_xy_m * options_.reset_sigma_xy_m,
                      options_.reset_sigma_xy_m * options_.reset_sigma_xy_m,
                      options_.reset_sigma_theta_rad * options_.reset_sigma_theta_rad)
          .asDiagonal();
  if (initialized_) {
    // (7) A 2D Pose Estimate (setPose) the reflectors contradict: said so, then followed
    //     the evidence.
    constexpr double kUserPoseWindowS = 5.0;
    std::ostringstream text;
    if (t_r - user_pose_t_ < kUserPoseWindowS) {
      text << "KALMAN_POSE_ESTIMATE_OVERRULED: the given pose disagrees with the reflectors by "
           << disagreement_m << " m; re-initialised from " << used << " reflectors";
    } else {
      text << "KALMAN_RECOVERY: re-initialised by triangulation from " << used << " reflectors, "
           << disagreement_m << " m from the estimate";
    }
    if (prior_resolved)
      text << "; of the poses that explain them equally, the one nearest the estimate, "
              "unconfirmed";
    problem(&stats_.recoveries, text.str());
  }
  reinitialised_t_ = t_r;
  lost_ = false;
  insertEvent(reset);
  replayFrom(t_r);
}

StateMatrix Localizer::reportedCovariance() const {
  StateMatrix P = ekf_.covariance();
  if (lost_ || unconfirmed_) {
    const double sxy = options_.lost_sigma_xy_m, st = options_.lost_sigma_theta_rad;
    P(kX, kX) += sxy * sxy;
    P(kY, kY) += sxy * sxy;
    P(kTheta, kTheta) += st * st;
  }
  return P;
}

void Localizer::checkMapHealth() {
  // Every scan whose observations are all processed, once, on the estimate now (each
  // observation moved by odometry to now): where the map's reflectors are seen.
  if (!initialized_ || lost_ || unconfirmed_) {  // placements may be wrong: scans skipped
    for (const auto& [number, outcome] : scans_) {
      if (outcome.last_t > time_) break;
      last_health_scan_ = std::max(last_health_scan_, number);
    }
    return;
  }
  const StateVector& x = ekf_.state();
  const StateMatrix& P = ekf_.covariance();
  const double c = std::cos(x(kTheta)), s = std::sin(x(kTheta));
  const auto& m = options_.mount;
  const Eigen::Vector2d sensor(x(kX) + c * m.x_m - s * m.y_m, x(kY) + s * m.x_m + c * m.y_m);
  for (const auto& [number, outcome] : scans_) {
    if (outcome.last_t > time_) break;
    if (number <= last_health_scan_) continue;
    last_health_scan_ = number;
    std::vector<PlacedObservation> placed;
    for (const auto& o : movedObservations(number, time_)) {
      PlacedObservation p;
      p.sensor = sensor;
      const Eigen::Vector2d b = o.in_base_r;
      p.position = Eigen::Vector2d(x(kX) + c * b.x() - s * b.y(), x(kY) + s * b.x() + c * b.y());
      // Along the ray the range's sigma, across it the bearing's (the pose's: in addScan,
      // once per reflector, not once per observation).
      const Eigen::Vector2d ray = (p.position - sensor).normalized();
      const double r = o.at_r.range_m;
      const double sr = std::max(options_.range_sigma_fraction * r, options_.range_sigma_min_m);
      const double sa = r * options_.bearing_sigma_rad;
      Eigen::Matrix2d U;
      U << ray.x(), -ray.y(), ray.y(), ray.x();
      p.covariance = U * Eigen::Vector2d(sr * sr, sa * sa).asDiagonal() * U.transpose();
      placed.push_back(p);
    }
    health_.addScan(outcome.last_t, x.head<3>(), P.topLeftCorner<3, 3>(), sensor, placed);
  }
}

}  // namespace nav_kalman
