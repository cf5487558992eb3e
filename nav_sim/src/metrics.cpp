#include "nav_sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <nav_tangent/time_limit.h>
#include <nav_world/common.h>

namespace nav_sim {
namespace {

using nav_world::kPi;

/// Truth interpolated at t (samples sorted by time); false outside their span.
bool truthAt(const std::vector<Sample>& truth, double t, Sample* out) {
  if (truth.empty() || t < truth.front().t_s || t > truth.back().t_s) return false;
  const auto it = std::lower_bound(truth.begin(), truth.end(), t,
                                   [](const Sample& s, double v) { return s.t_s < v; });
  if (it == truth.begin()) {
    *out = *it;
    return true;
  }
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  const double f = b.t_s > a.t_s ? (t - a.t_s) / (b.t_s - a.t_s) : 0.0;
  out->t_s = t;
  out->x = a.x + f * (b.x - a.x);
  out->y = a.y + f * (b.y - a.y);
  out->yaw = a.yaw + f * std::remainder(b.yaw - a.yaw, 2.0 * kPi);
  return true;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(10) << v;
  return s.str();
}

/// The world obstacle (not known in advance) nearest to a detected circle, when the
/// centres are closer than its radius plus 0.1 m; -1 otherwise.
int matchObstacle(const nav_world::World& world, const Eigen::Vector3d& c) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < world.obstacles.size(); ++k) {
    const auto& o = world.obstacles[k];
    if (o.known) continue;
    const double d = (o.center_m - c.head<2>()).norm();
    if (d < o.radius_m + 0.1 && d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

void detectionMetrics(const nav_world::World& world, const ScenarioRecord& r, Metrics* m) {
  if (r.detections.empty() && r.scans.empty() && r.sonar.empty()) return;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ObstacleMetrics> per(world.obstacles.size());
  std::vector<int> beams(world.obstacles.size());
  for (size_t k = 0; k < per.size(); ++k) per[k].index = static_cast<int>(k);
  // First sight: the first scan with three beams ending on the obstacle's surface, or
  // the first sonar echo from it, whichever came first.
  for (const auto& scan : r.scans) {
    Sample pose;
    if (!truthAt(r.truth, scan.t_s, &pose)) continue;
    const Eigen::Vector2d origin(pose.x + r.laser_mount_x_m * std::cos(pose.yaw),
                                 pose.y + r.laser_mount_x_m * std::sin(pose.yaw));
    std::fill(beams.begin(), beams.end(), 0);
    for (size_t i = 0; i < scan.ranges.size(); ++i) {
      const double range = scan.ranges[i];
      if (!std::isfinite(range) || range > r.sight_range_m) continue;
      const double a = pose.yaw + scan.angle_min_rad + static_cast<double>(i) * scan.increment_rad;
      const Eigen::Vector2d p = origin + range * Eigen::Vector2d(std::cos(a), std::sin(a));
      for (size_t k = 0; k < world.obstacles.size(); ++k) {
        const auto& o = world.obstacles[k];
        if (!o.known && std::abs((p - o.center_m).norm() - o.radius_m) < 0.05) ++beams[k];
      }
    }
    for (size_t k = 0; k < per.size(); ++k) {
      if (beams[k] >= 3 && !per[k].sighted) {
        per[k].sighted = true;
        per[k].first_sight_s = scan.t_s;
      }
    }
  }
  for (const auto& echo : r.sonar) {
    Sample pose;
    if (!std::isfinite(echo.range_m) || echo.index < 0 ||
        static_cast<size_t>(echo.index) >= r.sonar_mounts.size() ||
        !truthAt(r.truth, echo.t_s, &pose))
      continue;
    const Eigen::Vector3d& mount = r.sonar_mounts[static_cast<size_t>(echo.index)];
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const Eigen::Vector2d origin(pose.x + c * mount.x() - s * mount.y(),
                                 pose.y + s * mount.x() + c * mount.y());
    const double axis = pose.yaw + mount.z();
    for (size_t k = 0; k < world.obstacles.size(); ++k) {
      const auto& o = world.obstacles[k];
      if (o.known || (per[k].sighted && per[k].first_sight_s <= echo.t_s)) continue;
      const Eigen::Vector2d d = o.center_m - origin;
      const double off = std::abs(std::remainder(std::atan2(d.y(), d.x()) - axis, 2.0 * kPi));
      if (off <= 0.5 * r.sonar_fov_rad + std::asin(std::min(1.0, o.radius_m / d.norm())) &&
          std::abs(d.norm() - o.radius_m - echo.range_m) < 0.05) {
        per[k].sighted = true;
        per[k].first_sight_s = echo.t_s;
      }
    }
  }
  for (const auto& snap : r.detections) {
    for (const auto& c : snap.circles) {
      const int k = matchObstacle(world, c);
      if (k < 0) continue;
      auto& om = per[static_cast<size_t>(k)];
      if (!om.detected) {
        om.detected = true;
        om.detected_s = snap.t_s;
      }
      // The last estimate published wins (also for one forgotten before the end).
      const auto& o = world.obstacles[static_cast<size_t>(k)];
      om.center_error_m = (o.center_m - c.head<2>()).norm();
      om.radius_error_m = c.z() - o.radius_m;
    }
  }
  // False tracks: no obstacle there, or a second circle on one obstacle in one message.
  std::vector<Eigen::Vector2d> false_places;
  for (size_t i = 0; i < r.detections.size(); ++i) {
    std::vector<bool> taken(world.obstacles.size(), false);
    for (const auto& c : r.detections[i].circles) {
      const int k = matchObstacle(world, c);
      const bool duplicate = k >= 0 && taken[static_cast<size_t>(k)];
      if (k >= 0) taken[static_cast<size_t>(k)] = true;
      if (k >= 0 && !duplicate) continue;
      if (i + 1 == r.detections.size()) ++m->false_detections_at_end;
      const bool known_place =
          std::any_of(false_places.begin(), false_places.end(),
                      [&](const Eigen::Vector2d& p) { return (p - c.head<2>()).norm() < 0.1; });
      if (!known_place) false_places.emplace_back(c.head<2>());
    }
  }
  m->false_detections = static_cast<int>(false_places.size());
  int replanned = 0;
  for (auto& om : per) {
    if (world.obstacles[static_cast<size_t>(om.index)].known) continue;
    om.replan_s = nan;
    if (om.detected) {
      for (double t : r.plan_times_s) {
        if (t >= om.detected_s - 0.05 && t <= om.detected_s + 0.5 && t > r.plan_times_s.front()) {
          om.replan_s = t;
          break;
        }
      }
    }
    m->obstacles_sighted += om.sighted ? 1 : 0;
    if (!om.detected) {
      m->obstacles.push_back(om);
      continue;
    }
    ++m->obstacles_detected;
    m->center_error_mean_m += om.center_error_m;
    m->center_error_max_m = std::max(m->center_error_max_m, om.center_error_m);
    m->radius_error_mean_m += std::abs(om.radius_error_m);
    m->radius_error_max_m = std::max(m->radius_error_max_m, std::abs(om.radius_error_m));
    if (om.sighted) {
      m->sight_to_detect_max_s =
          std::max(m->sight_to_detect_max_s, om.detected_s - om.first_sight_s);
      if (std::isfinite(om.replan_s)) {
        const double dt = om.replan_s - om.first_sight_s;
        m->sight_to_replan_mean_s += dt;
        m->sight_to_replan_max_s = std::max(m->sight_to_replan_max_s, dt);
        ++replanned;
      }
    }
    m->obstacles.push_back(om);
  }
  if (m->obstacles_detected > 0) {
    m->center_error_mean_m /= m->obstacles_detected;
    m->radius_error_mean_m /= m->obstacles_detected;
  }
  if (replanned > 0) m->sight_to_replan_mean_s /= replanned;
}

void slowdownMetrics(const nav_world::World& world, const ScenarioRecord& r, Metrics* m) {
  const double half = 0.5 * world.robot.max_wheel_speed_mps;
  constexpr size_t kSpan = 5;  // speed over 5 samples (50 ms at 100 Hz)
  bool fast = false;
  for (size_t i = kSpan; i < r.truth.size(); ++i) {
    const auto& a = r.truth[i - kSpan];
    const auto& b = r.truth[i];
    if (b.t_s <= a.t_s) continue;
    const double v = std::hypot(b.x - a.x, b.y - a.y) / (b.t_s - a.t_s);
    if (v >= half) {
      fast = true;
      continue;
    }
    if (!fast) continue;
    fast = false;
    bool near_waypoint = false;
    for (const auto& w : world.route)
      near_waypoint = near_waypoint || std::hypot(b.x - w.x(), b.y - w.y()) < 1.0;
    if (near_waypoint) continue;
    ++m->slowdowns;
    for (size_t p = 1; p < r.plan_times_s.size(); ++p) {
      if (r.plan_times_s[p] <= b.t_s && r.plan_times_s[p] >= b.t_s - 2.0) {
        ++m->late_detection_slowdowns;
        break;
      }
    }
  }
}

}  // namespace

std::vector<std::pair<double, double>> localizationErrors(const ScenarioRecord& record) {
  std::vector<std::pair<double, double>> out;
  out.reserve(record.estimate.size());
  for (const auto& e : record.estimate) {
    Sample t;
    if (truthAt(record.truth, e.t_s, &t)) out.emplace_back(e.t_s, std::hypot(e.x - t.x, e.y - t.y));
  }
  return out;
}

namespace {

/// Distance from p to the segment a-b.
double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + f * ab - p).norm();
}

/// How far behind and ahead of the last nearest piece the next search looks (pieces of
/// 2 cm: 1 m back, 5 m ahead; a sample is 10 ms, at most a few millimetres of travel).
constexpr int kSearchBack = 50, kSearchAhead = 250;
/// The robot steers by its estimate: while that settles (the first 2 s, as for the
/// localization figures) and after a disturbance, the truth is off the plan by the
/// estimate's error; and it starts from rest, turning onto the plan. The undisturbed
/// cross-track leaves out the first 2 s of motion (from the first plan with points: a
/// robot that waited for obstacle detection starts later, measured 19.8 mm 0.8 s after a
/// start at 3.9 s in the 24-obstacle room) and the 2 s from each disturbance's start (its
/// duration not counted; the recovery target is 0.5 s).
constexpr double kSettleS = 2.0;
constexpr double kDisturbedS = 2.0;
/// Where a new plan joins the executed path, its points this close are left out (m).
constexpr double kJunctionM = 0.02;
/// A heading change above this at one point of a plan is a corner: a stop and a turn on
/// the spot (nav_tangent::minimumTime's default, which the controller's corner_rad is).
constexpr double kCornerRad = 0.2;

}  // namespace

void trackingMetrics(const nav_world::World& world, const ScenarioRecord& r, Metrics* m) {
  m->cross_track_max_m = m->cross_track_rms_m = m->cross_track_max_undisturbed_m = 0.0;
  m->time_limit_s = m->time_ratio_to_limit = std::numeric_limits<double>::quiet_NaN();
  if (r.plans.empty() || r.plan_times_s.size() != r.plans.size()) return;
  const double t_end = r.reached ? r.reached_t_s : std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> executed;
  size_t plan = 0;            // in force
  int at = 0;                 // the piece of it nearest to the robot
  std::vector<size_t> joins;  // where a plan joined the executed path
  size_t junction_from = 0;   // the first point of the plan in force on the executed path
  double sum2 = 0.0;
  long n = 0;
  double motion_t = r.plan_times_s.front();  // the first plan with points
  for (size_t k = 0; k < r.plans.size(); ++k) {
    if (!r.plans[k].empty()) {
      motion_t = r.plan_times_s[k];
      break;
    }
  }
  for (const auto& s : r.truth) {
    if (s.t_s < r.plan_times_s.front() || s.t_s > t_end) continue;
    while (plan + 1 < r.plans.size() && r.plan_times_s[plan + 1] <= s.t_s) {
      // Executed: the plan up to the robot's progress along it (the start of the piece
      // it was on, behind it), then the next plan from where it leads on (its points
      // within 2 cm of the junction dropped: the robot's few millimetres off the old
      // plan are no corner).
      const auto& done = r.plans[plan];
      const size_t upto = std::min(static_cast<size_t>(at) + 1, done.size());
      for (size_t k = junction_from; k < upto; ++k) executed.push_back(done[k]);
      ++plan;
      at = 0;
      const auto& next = r.plans[plan];
      size_t from = 0;
      while (!executed.empty() && from + 1 < next.size() &&
             (next[from] - executed.back()).norm() < kJunctionM) {
        ++from;
      }
      junction_from = from;
      // Both ends of the junction's chord: no corner and no bend at either.
      if (!executed.empty()) joins.insert(joins.end(), {executed.size() - 1, executed.size()});
    }
    const auto& pts = r.plans[plan];
    if (pts.empty()) continue;
    const Eigen::Vector2d p(s.x, s.y);
    // A one-point plan is its point; else the nearest piece in the window (ties keep the
    // robot's progress: a lap that passes the plan's start again does not go back to it).
    double best =
        pts.size() == 1 ? (pts.front() - p).norm() : std::numeric_limits<double>::infinity();
    int best_at = at;
    const int last = static_cast<int>(pts.size()) - 2;
    for (int j = std::max(0, at - kSearchBack); j <= std::min(last, at + kSearchAhead); ++j) {
      const double d =
          distanceToSegment(p, pts[static_cast<size_t>(j)], pts[static_cast<size_t>(j) + 1]);
      if (d < best) {
        best = d;
        best_at = j;
      }
    }
    at = best_at;
    sum2 += best * best;
    ++n;
    const bool disturbed = s.t_s < motion_t + kSettleS ||
                           std::any_of(world.disturbances.begin(), world.disturbances.end(),
                                       [&](const nav_world::Disturbance& d) {
                                         return s.t_s >= d.t_s && s.t_s < d.t_s + kDisturbedS;
                                       });
    if (!disturbed)
      m->cross_track_max_undisturbed_m = std::max(m->cross_track_max_undisturbed_m, best);
    if (best > m->cross_track_max_m) {
      m->cross_track_max_m = best;
      m->cross_track_max_t_s = s.t_s;
      m->cross_track_max_at = p;
    }
  }
  if (n > 0) m->cross_track_rms_m = std::sqrt(sum2 / static_cast<double>(n));
  for (size_t k = junction_from; k < r.plans[plan].size(); ++k) {
    executed.push_back(r.plans[plan][k]);
  }
  if (!r.reached || executed.size() < 2) return;
  nav_tangent::MotionLimits limits;
  limits.wheel_base_m = world.robot.wheel_base_m;
  limits.max_wheel_speed_mps = world.robot.max_wheel_speed_mps;
  limits.max_wheel_accel_mps2 = world.robot.max_wheel_accel_mps2;
  m->time_limit_s = nav_tangent::minimumTime(executed, limits, kCornerRad, joins);
  // The robot starts at rest with its own heading: where the path leaves in another
  // direction (by more than a corner), the turn on the spot to it comes first.
  const auto first = std::find_if(r.truth.begin(), r.truth.end(),
                                  [&](const Sample& s) { return s.t_s >= motion_t; });
  const auto away = std::find_if(executed.begin(), executed.end(), [&](const Eigen::Vector2d& q) {
    return (q - executed.front()).norm() >= kJunctionM;
  });
  if (first != r.truth.end() && away != executed.end()) {
    const Eigen::Vector2d d = *away - executed.front();
    const double turn = std::abs(nav_world::wrapPi(std::atan2(d.y(), d.x()) - first->yaw));
    if (turn > kCornerRad) m->time_limit_s += nav_tangent::turnInPlaceTime(turn, limits);
  }
  if (m->time_limit_s > 0.0) m->time_ratio_to_limit = m->time_to_goal_s / m->time_limit_s;
}

void wheelCommandMetrics(const ScenarioRecord& r, Metrics* m) {
  const auto& c = r.wheel_commands;
  m->wheel_commands = static_cast<int>(c.size());
  size_t earlier = c.size();  // the last command stamped before c[i] (none yet)
  for (size_t i = 0; i < c.size(); ++i) {
    m->wheel_speed_max_mps =
        std::max({m->wheel_speed_max_mps, std::abs(c[i].left_mps), std::abs(c[i].right_mps)});
    // A command with the stamp of the one before replaces it: both against the last
    // command before that stamp (a jump at one instant is not hidden).
    if (i > 0 && c[i].t_s > c[i - 1].t_s) earlier = i - 1;
    if (earlier == c.size() || !(c[i].t_s > c[earlier].t_s)) continue;
    const auto& p = c[earlier];
    const double a =
        std::max(std::abs(c[i].left_mps - p.left_mps), std::abs(c[i].right_mps - p.right_mps)) /
        (c[i].t_s - p.t_s);
    if (a > m->wheel_accel_max_mps2) {
      m->wheel_accel_max_mps2 = a;
      m->wheel_accel_max_t_s = c[i].t_s;
    }
  }
}

Metrics computeMetrics(const nav_world::World& world, const ScenarioRecord& r) {
  Metrics m;
  m.reached = r.reached;
  m.end_reason = r.end_reason;
  // From the first plan (the robot starts moving) to the stop at the goal.
  const double t0 = r.plan_times_s.empty() ? 0.0 : r.plan_times_s.front();
  m.time_to_goal_s = r.reached ? r.reached_t_s - t0 : std::numeric_limits<double>::quiet_NaN();
  m.planned_length_m = r.planned_length_m;
  m.replans = std::max(0, static_cast<int>(r.plans.size()) - 1);
  m.plans_missed = r.plans_missed;
  for (size_t i = 1; i < r.truth.size(); ++i) {
    m.path_length_m += std::hypot(r.truth[i].x - r.truth[i - 1].x, r.truth[i].y - r.truth[i - 1].y);
  }
  if (!r.truth.empty() && !world.route.empty()) {
    m.final_position_error_m =
        std::hypot(r.truth.back().x - world.goal().x(), r.truth.back().y - world.goal().y());
  }
  // Clearance to the collision circles r_B + r_R along the true trajectory.
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  for (const auto& s : r.truth) {
    for (const auto& o : world.obstacles) {
      const double d = std::hypot(s.x - o.center_m.x(), s.y - o.center_m.y()) -
                       (o.radius_m + world.robot.radius_m);
      m.min_clearance_m = std::min(m.min_clearance_m, d);
    }
  }
  // Localization after the first 2 s.
  double sum2 = 0.0, head2 = 0.0;
  int n = 0;
  for (const auto& e : r.estimate) {
    Sample t;
    if (e.t_s < 2.0 || !truthAt(r.truth, e.t_s, &t)) continue;
    const double d = std::hypot(e.x - t.x, e.y - t.y);
    const double h = std::remainder(e.yaw - t.yaw, 2.0 * kPi) * 180.0 / kPi;
    sum2 += d * d;
    head2 += h * h;
    m.loc_max_m = std::max(m.loc_max_m, d);
    ++n;
  }
  if (n > 0) {
    m.loc_rms_m = std::sqrt(sum2 / n);
    m.heading_rms_deg = std::sqrt(head2 / n);
  }
  // Overconfidence: from the first pose on (a stretch ends at the next pose that is right
  // or says it may be wrong).
  double stretch_start = -1.0;
  for (const auto& e : r.estimate) {
    Sample t;
    if (!truthAt(r.truth, e.t_s, &t)) continue;
    const bool wrong = std::hypot(e.x - t.x, e.y - t.y) > kOverconfidentErrorM;
    const bool claims_right = 3.0 * e.sigma_xy_m < kOverconfidentErrorM;
    if (wrong && claims_right) {
      ++m.overconfident_poses;
      if (stretch_start < 0.0) stretch_start = e.t_s;
      m.overconfident_max_s = std::max(m.overconfident_max_s, e.t_s - stretch_start);
    } else {
      stretch_start = -1.0;
    }
  }
  const auto errors = localizationErrors(r);
  for (const auto& d : world.disturbances) {
    double last_bad = -1.0;
    for (const auto& [t, err] : errors) {
      if (t >= d.t_s && t <= d.t_s + 20.0 && err >= 0.02) last_bad = t;
    }
    m.recovery_s.push_back(last_bad < 0.0 ? 0.0 : last_bad - d.t_s);
  }
  detectionMetrics(world, r, &m);
  slowdownMetrics(world, r, &m);
  trackingMetrics(world, r, &m);
  wheelCommandMetrics(r, &m);
  m.real_time_factor = r.wall_s > 0.0 ? r.sim_s / r.wall_s : 0.0;
  if (r.planned_length_m > 0.0 && m.reached) {
    m.time_ratio = m.time_to_goal_s / (r.planned_length_m / world.robot.max_wheel_speed_mps);
  }
  return m;
}

std::string jsonQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string toJson(const Metrics& m) {
  std::ostringstream s;
  s << "{\n";
  s << "  \"reached\": " << (m.reached ? "true" : "false") << ",\n";
  s << "  \"end_reason\": " << jsonQuoted(m.end_reason) << ",\n";
  s << "  \"time_to_goal_s\": " << number(m.time_to_goal_s) << ",\n";
  s << "  \"path_length_m\": " << number(m.path_length_m) << ",\n";
  s << "  \"planned_length_m\": " << number(m.planned_length_m) << ",\n";
  s << "  \"time_ratio\": " << number(m.time_ratio) << ",\n";
  s << "  \"time_limit_s\": " << number(m.time_limit_s) << ",\n";
  s << "  \"time_ratio_to_limit\": " << number(m.time_ratio_to_limit) << ",\n";
  s << "  \"cross_track_max_m\": " << number(m.cross_track_max_m) << ",\n";
  s << "  \"cross_track_rms_m\": " << number(m.cross_track_rms_m) << ",\n";
  s << "  \"cross_track_max_undisturbed_m\": " << number(m.cross_track_max_undisturbed_m) << ",\n";
  s << "  \"cross_track_max_t_s\": " << number(m.cross_track_max_t_s) << ",\n";
  s << "  \"wheel_commands\": " << m.wheel_commands << ",\n";
  s << "  \"wheel_speed_max_mps\": " << number(m.wheel_speed_max_mps) << ",\n";
  s << "  \"wheel_accel_max_mps2\": " << number(m.wheel_accel_max_mps2) << ",\n";
  s << "  \"wheel_accel_max_t_s\": " << number(m.wheel_accel_max_t_s) << ",\n";
  s << "  \"final_position_error_m\": " << number(m.final_position_error_m) << ",\n";
  s << "  \"min_clearance_m\": " << number(m.min_clearance_m) << ",\n";
  s << "  \"loc_rms_m\": " << number(m.loc_rms_m) << ",\n";
  s << "  \"loc_max_m\": " << number(m.loc_max_m) << ",\n";
  s << "  \"heading_rms_deg\": " << number(m.heading_rms_deg) << ",\n";
  s << "  \"overconfident_poses\": " << m.overconfident_poses << ",\n";
  s << "  \"overconfident_max_s\": " << number(m.overconfident_max_s) << ",\n";
  s << "  \"recovery_s\": [";
  for (size_t i = 0; i < m.recovery_s.size(); ++i) s << (i ? ", " : "") << number(m.recovery_s[i]);
  s << "],\n";
  s << "  \"replans\": " << m.replans << ",\n";
  s << "  \"plans_missed\": " << m.plans_missed << ",\n";
  if (!m.obstacles.empty()) {
    s << "  \"obstacles_sighted\": " << m.obstacles_sighted << ",\n";
    s << "  \"obstacles_detected\": " << m.obstacles_detected << ",\n";
    s << "  \"false_detections\": " << m.false_detections << ",\n";
    s << "  \"false_detections_at_end\": " << m.false_detections_at_end << ",\n";
    s << "  \"detection_center_error_mean_m\": " << number(m.center_error_mean_m) << ",\n";
    s << "  \"detection_center_error_max_m\": " << number(m.center_error_max_m) << ",\n";
    s << "  \"detection_radius_error_mean_m\": " << number(m.radius_error_mean_m) << ",\n";
    s << "  \"detection_radius_error_max_m\": " << number(m.radius_error_max_m) << ",\n";
    s << "  \"sight_to_detect_max_s\": " << number(m.sight_to_detect_max_s) << ",\n";
    s << "  \"sight_to_replan_mean_s\": " << number(m.sight_to_replan_mean_s) << ",\n";
    s << "  \"sight_to_replan_max_s\": " << number(m.sight_to_replan_max_s) << ",\n";
    s << "  \"detections\": [";
    for (size_t i = 0; i < m.obstacles.size(); ++i) {
      const auto& o = m.obstacles[i];
      s << (i ? ",\n    " : "\n    ") << "{\"index\": " << o.index
        << ", \"sighted\": " << (o.sighted ? "true" : "false")
        << ", \"detected\": " << (o.detected ? "true" : "false")
        << ", \"first_sight_s\": " << number(o.sighted ? o.first_sight_s : std::nan(""))
        << ", \"detected_s\": " << number(o.detected ? o.detected_s : std::nan(""))
        << ", \"replan_s\": " << number(o.replan_s)
        << ", \"center_error_m\": " << number(o.detected ? o.center_error_m : std::nan(""))
        << ", \"radius_error_m\": " << number(o.detected ? o.radius_error_m : std::nan("")) << "}";
    }
    s << "],\n";
  }
  s << "  \"slowdowns\": " << m.slowdowns << ",\n";
  s << "  \"late_detection_slowdowns\": " << m.late_detection_slowdowns << ",\n";
  s << "  \"real_time_factor\": " << number(m.real_time_factor) << "\n";
  s << "}\n";
  return s.str();
}

}  // namespace nav_sim
