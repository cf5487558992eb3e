#include "nav_kalman/localizer.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>

#include <nav_world/common.h>

namespace nav_kalman {
namespace {

using nav_world::kPi;

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void LocalizerOptions::validate() const {
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw ConfigError("localizer option " + what);
  };
  check(finite(wheel_radius_m) && wheel_radius_m > 0.0, "wheel_radius_m must be > 0");
  check(finite(wheel_base_m) && wheel_base_m > 0.0, "wheel_base_m must be > 0");
  check(finite(mount.x_m) && finite(mount.y_m) && finite(mount.yaw_rad), "mount must be finite");
  check(finite(range_sigma_fraction) && range_sigma_fraction > 0.0,
        "range_sigma_fraction must be > 0");
  check(finite(range_sigma_min_m) && range_sigma_min_m > 0.0, "range_sigma_min_m must be > 0");
  check(finite(bearing_sigma_rad) && bearing_sigma_rad > 0.0, "bearing_sigma_rad must be > 0");
  check(gate_chi2 > 0.0 && association_gate_chi2 > 0.0 && pose_gate_chi2 > 0.0,
        "gates must be > 0");
  check(recovery_scans >= 1, "recovery_scans must be >= 1");
  check(recovery_scans_translation >= recovery_scans,
        "recovery_scans_translation must be >= recovery_scans");
  check(finite(recovery_heading_rad) && recovery_heading_rad >= 0.0,
        "recovery_heading_rad must be >= 0");
  check(triangulation_max_rms > 0.0, "triangulation_max_rms must be > 0");
  check(finite(global_gate_sigmas) && global_gate_sigmas > 0.0, "global_gate_sigmas must be > 0");
  check(finite(history_s) && history_s >= 0.2, "history_s must be >= 0.2");
  check(reset_sigma_xy_m > 0.0 && reset_sigma_theta_rad > 0.0, "reset sigmas must be > 0");
  check(finite(lost_sigma_xy_m) && lost_sigma_xy_m >= 0.0 && finite(lost_sigma_theta_rad) &&
            lost_sigma_theta_rad >= 0.0,
        "lost sigmas must be >= 0");
  check(finite(recovery_prior_m) && recovery_prior_m >= 0.0 && finite(recovery_prior_rad) &&
            recovery_prior_rad >= 0.0,
        "recovery_prior_m and recovery_prior_rad must be >= 0");
  for (const auto& [id, p] : reflectors) {
    check(id >= 0 && p.allFinite(),
          "reflector " + std::to_string(id) + " needs id >= 0 and a finite position");
  }
  health.validate();
}

namespace {

ConstellationOptions constellationOptions(const LocalizerOptions& o) {
  o.validate();
  ConstellationOptions c;
  c.range_sigma_fraction = o.range_sigma_fraction;
  c.range_sigma_min_m = o.range_sigma_min_m;
  c.bearing_sigma_rad = o.bearing_sigma_rad;
  c.max_rms = o.triangulation_max_rms;
  c.gate_sigmas = o.global_gate_sigmas;
  return c;
}

}  // namespace

Localizer::Localizer(LocalizerOptions options)
    : options_(std::move(options)),
      matcher_(options_.reflectors, options_.mount, constellationOptions(options_)),
      health_(options_.health, options_.reflectors) {}

void Localizer::problem(long* counter, const std::string& text) {
  ++*counter;
  stats_.last_problem = text;
}

void Localizer::setPose(double t_s, const Eigen::Vector3d& pose,
                        const Eigen::Matrix3d& covariance) {
  if (!finite(t_s) || !pose.allFinite() || !covariance.allFinite()) {
    problem(&stats_.invalid, "KALMAN_BAD_POSE: initial pose is not finite");
    return;
  }
  user_pose_t_ = t_s;
  unconfirmed_ = false;  // the user's word; the scans still overrule it (checkRecovery)
  Event e;
  e.kind = Event::Kind::kReset;
  e.t = wheels_.empty() ? t_s
                        : std::clamp(t_s, wheels_.front().t_s, std::max(wheels_.back().t_s, t_s));
  e.pose = pose;
  e.covariance = covariance;
  insertEvent(e);
  if (!wheels_.empty() && e.t <= time_) replayFrom(e.t);
}

bool Localizer::addWheels(const WheelSample& s) {
  if (!finite(s.t_s) || !finite(s.left_rad) || !finite(s.right_rad) || !finite(s.left_radps) ||
      !finite(s.right_radps)) {
    problem(&stats_.invalid, "KALMAN_BAD_ODOM: wheel sample is not finite");
    return false;
  }
  if (!wheels_.empty() && s.t_s <= wheels_.back().t_s) {
    problem(&stats_.out_of_order, "KALMAN_OLD_ODOM: wheel sample not newer than the last one");
    return false;
  }
  wheels_.push_back(s);
  ++stats_.wheel_samples;
  if (wheels_.size() == 1) time_ = s.t_s;
  process(s.t_s);
  trim();
  return true;
}

void Localizer::addScan(const ReflectorScan& scan) {
  const size_t n = scan.range_m.size();
  if (n != scan.bearing_rad.size() || n != scan.id.size() || !finite(scan.stamp_s) ||
      !finite(scan.scan_time_s) || scan.scan_time_s < 0.0) {
    problem(&stats_.invalid,
            "KALMAN_BAD_SCAN: range, bearing and id differ in length, or bad stamp");
    return;
  }
  const long number = scan_count_++;
  ++stats_.scans;
  std::vector<Event> batch;
  for (size_t i = 0; i < n; ++i) {
    const double r = scan.range_m[i], b = scan.bearing_rad[i];
    if (!finite(r) || !finite(b) || r <= 0.0) {
      problem(&stats_.invalid,
              "KALMAN_BAD_SCAN: reflector with a non-finite or non-positive range");
      continue;
    }
    Event e;
    e.kind = Event::Kind::kReflector;
    e.scan = number;
    // (1) Each reflector at the instant the head passed it.
    double frac = std::fmod(b, 2.0 * kPi);
    if (frac < 0.0) frac += 2.0 * kPi;
    e.t = scan.stamp_s + scan.scan_time_s * frac / (2.0 * kPi);
    e.range = r;
    e.bearing = b;
    e.id = scan.id[i];
    batch.push_back(e);
  }
  if (batch.empty()) return;
  std::sort(batch.begin(), batch.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  if (!wheels_.empty() && batch.front().t <= snapshots_.front().t) {
    problem(&stats_.stale, "KALMAN_STALE: reflector scan older than the history");
    return;
  }
  ScanOutcome& outcome = scans_[number];
  outcome.first_t = batch.front().t;
  outcome.last_t = batch.back().t;
  for (const auto& e : batch) insertEvent(e);
  if (!wheels_.empty() && batch.front().t <= time_) {
    replayFrom(batch.front().t);
  }
}

void Localizer::addSensorPose(const SensorPose& p) {
  if (!finite(p.t_s) || !p.pose.allFinite() || !p.covariance.allFinite()) {
    problem(&stats_.invalid, "KALMAN_BAD_NAV200_POSE: not finite");
    return;
  }
  if (!wheels_.empty() && p.t_s <= snapshots_.front().t) {
    problem(&stats_.stale, "KALMAN_STALE: NAV200 pose older than the history");
    return;
  }
  Event e;
  e.kind = Event::Kind::kSensorPose;
  e.t = p.t_s;
  e.pose = p.pose;
  e.covariance = p.covariance;
  insertEvent(e);
  if (!wheels_.empty() && e.t <= time_) replayFrom(e.t);
}

Localizer::Event Localizer::resetOnSensorPose(const Event& e) const {
  // base_link = nav200_link - mount; the NAV200's covariance for the pose.
  Event reset = e;
  reset.kind = Event::Kind::kReset;
  reset.seen = true;
  reset.pose = basePoseFromSensor(e.pose, options_.mount);
  return reset;
}

void Localizer::insertEvent(const Event& e) {
  const auto pos = std::upper_bound(events_.begin(), events_.end(), e.t,
                                    [](double t, const Event& x) { return t < x.t; });
  const size_t index = static_cast<size_t>(pos - events_.begin());
  events_.insert(pos, e);
  if (index < next_event_) ++next_event_;  // only happens before a replay
}

void Localizer::replayFrom(double t) {
  // (2) Rewind to the last snapshot strictly before t ...
  size_t k = snapshots_.size();
  while (k > 0 && snapshots_[k - 1].t >= t) --k;
  if (k == 0) k = 1;  // the oldest state we have (addScan rejects older measurements)
  const Snapshot& s = snapshots_[k - 1];
  ekf_.reset(s.x, s.P);
  initialized_ = s.initialized;
  time_ = s.t;
  snapshots_.resize(k);
  next_event_ =
      static_cast<size_t>(std::upper_bound(events_.begin(), events_.end(), s.t,
                                           [](double v, const Event& x) { return v < x.t; }) -
                          events_.begin());
  // The replayed observations' outcomes are taken back from their scans (only theirs: a
  // scan may be partly before the snapshot).
  for (size_t i = next_event_; i < events_.size(); ++i) {
    Event& e = events_[i];
    if (e.kind != Event::Kind::kReflector || e.counted == 0) continue;
    auto it = scans_.find(e.scan);
    if (it != scans_.end()) --(e.counted > 0 ? it->second.accepted : it->second.failed);
    e.counted = 0;
  }
  // ... and replay from there up to the newest wheel sample.
  process(wheels_.back().t_s);
}

void Localizer::process(double until_t) {
  while (true) {
    const bool has_event = next_event_ < events_.size() && events_[next_event_].t <= until_t;
    const bool has_wheel = snapshots_.size() < wheels_.size();
    if (has_event && (!has_wheel || events_[next_event_].t <= wheels_[snapshots_.size()].t_s)) {
      Event& e = events_[next_event_++];
      predictTo(e.t);
      applyEvent(e);
    } else if (has_wheel) {
      const WheelSample& w = wheels_[snapshots_.size()];
      predictTo(w.t_s);
      time_ = w.t_s;
      snapshots_.push_back(Snapshot{w.t_s, ekf_.state(), ekf_.covariance(), initialized_});
    } else {
      break;
    }
  }
  checkRecovery();
  checkMapHealth();
}

bool Localizer::wheelsAt(double t, double* left, double* right, double* vl, double* vr) const {
  if (wheels_.empty()) return false;
  const auto it = std::lower_bound(wheels_.begin(), wheels_.end(), t,
                                   [](const WheelSample& w, double v) { return w.t_s < v; });
  if (it == wheels_.begin() || it == wheels_.end()) {
    const WheelSample& w = it == wheels_.end() ? wheels_.back() : wheels_.front();
    *left = w.left_rad;
    *right = w.right_rad;
    *vl = w.left_radps;
    *vr = w.right_radps;
    return true;
  }
  const WheelSample& b = *it;
  const WheelSample& a = *(it - 1);
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  *left = a.left_rad + f * (b.left_rad - a.left_rad);
  *right = a.right_rad + f * (b.right_rad - a.right_rad);
  *vl = a.left_radps + f * (b.left_radps - a.left_radps);
  *vr = a.right_radps + f * (b.right_radps - a.right_radps);
  return true;
}

void Localizer::predictTo(double t) {
  if (t <= time_) return;
  if (initialized_) {
    double l0, r0, l1, r1, vl, vr, unused_l, unused_r;
    wheelsAt(time_, &l0, &r0, &unused_l, &unused_r);
    wheelsAt(t, &l1, &r1, &vl, &vr);
    const double rw = options_.wheel_radius_m;
    OdometryIncrement u;
    u.left_m = rw * (l1 - l0);
    u.right_m = rw * (r1 - r0);
    u.dt_s = t - time_;
    u.v_mps = 0.5 * rw * (vl + vr);
    u.omega_radps = rw * (vr - vl) / options_.wheel_base_m;
    ekf_.predict(u, options_.wheel_base_m, options_.noise);
  }
  time_ = t;
}

void Localizer::applyEvent(Event& e) {
  switch (e.kind) {
    case Event::Kind::kReset: {
      double l, r, vl, vr;
      StateVector x = StateVector::Zero();
      x.head<3>() = e.pose;
      if (wheelsAt(e.t, &l, &r, &vl, &vr)) {
        x(kV) = 0.5 * options_.wheel_radius_m * (vl + vr);
        x(kOmega) = options_.wheel_radius_m * (vr - vl) / options_.wheel_base_m;
      }
      StateMatrix P = StateMatrix::Zero();
      P.topLeftCorner<3, 3>() = e.covariance;
      P(kV, kV) = options_.noise.velocity_m2ps2;
      P(kOmega, kOmega) = options_.noise.omega_rad2ps2;
      // The wheels are the same after a jump or a kidnap: what the filter learnt of their
      // scales stays (from the first start: nominal, within a percent).
      if (initialized_) {
        x.tail<2>() = ekf_.state().tail<2>();
        P.bottomRightCorner<2, 2>() = ekf_.covariance().bottomRightCorner<2, 2>();
      } else {
        P(kScaleL, kScaleL) = P(kScaleR, kScaleR) = options_.noise.wheel_scale_initial_var;
      }
      ekf_.reset(x, P);
      initialized_ = true;
      break;
    }
    case Event::Kind::kSensorPose: {
      if (!initialized_) {
        e = resetOnSensorPose(e);
        applyEvent(e);
        break;
      }
      const Correction c =
          ekf_.correctSensorPose(e.pose, e.covariance, options_.mount, options_.pose_gate_chi2);
      if (e.seen) break;
      e.seen = true;
      if (c.applied) {
        ++stats_.poses_accepted;
        rejected_poses_ = rejected_poses_translation_ = 0;
        break;
      }
      problem(&stats_.poses_rejected, "KALMAN_GATE: NAV200 pose outside the gate");
      // Lost (a jump, a slip, a push): the NAV200 is the reference in this mode, so after
      // recovery_scans poses in a row outside the gate the filter restarts on the last one;
      // a disagreement in position only (the heading within recovery_heading_rad: more
      // likely a glitch of the data) waits for recovery_scans_translation. The event
      // becomes the reset, so that a replay of the history resets here again.
      ++rejected_poses_;
      const bool heading_kept = std::abs(wrapPi(c.innovation(2))) < options_.recovery_heading_rad;
      rejected_poses_translation_ = heading_kept ? rejected_poses_translation_ + 1 : 0;
      const int needed = rejected_poses_translation_ >= rejected_poses_
                             ? options_.recovery_scans_translation
                             : options_.recovery_scans;
      if (rejected_poses_ >= needed) {
        rejected_poses_ = rejected_poses_translation_ = 0;
        e = resetOnSensorPose(e);
        applyEvent(e);
        problem(&stats_.pose_recoveries,
                "KALMAN_POSE_RECOVERY: the filter restarted on the NAV200's pose after " +
                    std::to_string(needed) + " poses outside the gate");
      }
      break;
    }
    case Event::Kind::kReflector:
      applyReflector(e);
      break;
  }
}

std::optional<int> Localizer::associate(double range_m, double bearing_rad) const {
  // (3) Nearest neighbour by Mahalanobis distance; two candidates inside the gate: drop.
  int best = -1, candidates = 0;
  double best_d2 = options_.association_gate_chi2;
  const double sr = std::max(options_.range_sigma_fraction * range_m, options_.range_sigma_min_m);
  for (const auto& [id, position] : options_.reflectors) {
    Eigen::Vector2d z;
    Eigen::Matrix2d S;
    ekf_.predictReflector(position, options_.mount, sr, options_.bearing_sigma_rad, &z, &S);
    const Eigen::Vector2d nu(range_m - z(0), wrapPi(bearing_rad - z(1)));
    const double d2 = nu.dot(S.ldlt().solve(nu));
    if (d2 <= options_.association_gate_chi2) {
      ++candidates;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = id;
      }
    }
  }
  if (candidates > 1) return kAmbiguousMatch;
  if (best < 0) return std::nullopt;
  return best;
}

void Localizer::applyReflector(Event& e) {
  if (!initialized_) return;
  auto outcome = scans_.find(e.scan);
  auto count = [&](int sign) {  // into the scan's outcome, once per application
    if (outcome == scans_.end()) return;
    ++(sign > 0 ? outcome->second.accepted : outcome->second.failed);
    e.counted = sign;
  };
  const bool first = !e.seen;
  e.seen = true;
  if (first) ++stats_.observations;
  int id = e.id;
  if (id < 0) {
    const auto match = associate(e.range, e.bearing);
    if (!match) {
      if (first)
        problem(&stats_.unassociated, "KALMAN_ASSOCIATION: no map reflector within the gate");
      count(-1);
      return;
    }
    if (*match == kAmbiguousMatch) {
      if (first) problem(&stats_.ambiguous, "KALMAN_ASSOCIATION: ambiguous reflector dropped");
      return;
    }
    id = *match;
  }
  const auto it = options_.reflectors.find(id);
  if (it == options_.reflectors.end()) {
    if (first)
      problem(&stats_.unknown_id,
              "KALMAN_UNKNOWN_REFLECTOR: id " + std::to_string(id) + " not in the map");
    return;
  }
  if (options_.exclude_moved && health_.excluded(id)) {
    // Found moved (map health): not where the map says, so no evidence of the pose.
    if (first)
      problem(&stats_.excluded_moved, "KALMAN_MAP_MOVED: reflector " + std::to_string(id) +
                                          " is left out: it moved (see the map health)");
    return;
  }
  const double sr = std::max(options_.range_sigma_fraction * e.range, options_.range_sigma_min_m);
  const Correction c =
      ekf_.correctReflector(it->second, e.range, e.bearing, sr, options_.bearing_sigma_rad,
                            options_.mount, options_.gate_chi2);
  stats_.last_innovation_range_m = c.innovation(0);
  stats_.last_innovation_bearing_rad = c.innovation(1);
  if (c.applied) {
    if (first) ++stats_.accepted;
    count(+1);
  } else {
    if (first)
      problem(&stats_.rejected_gate, "KALMAN_GATE: reflector observation outside the gate");
    count(-1);
  }
}

void Localizer::trim() {
  const double horizon = time_ - options_.history_s;
  while (snapshots_.size() > 2 && snapshots_[1].t < horizon) {
    snapshots_.pop_front();
    wheels_.pop_front();
  }
  const double oldest = snapshots_.front().t;
  size_t drop = 0;
  while (drop < events_.size() && drop < next_event_ && events_[drop].t < oldest) ++drop;
  if (drop > 0) {
    events_.erase(events_.begin(), events_.begin() + static_cast<long>(drop));
    next_event_ -= drop;
  }
  while (!scans_.empty() && scans_.begin()->second.last_t < oldest) scans_.erase(scans_.begin());
}

}  // namespace nav_kalman
