#include "nav_sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace nav_sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

Metrics computeMetrics(const nav_world::World& world, const ScenarioRecord& r) {
  Metrics m;
  m.reached = r.reached;
  // From the first plan (the robot starts moving) to the stop at the goal.
  const double t0 = r.plan_times_s.empty() ? 0.0 : r.plan_times_s.front();
  m.time_to_goal_s = r.reached ? r.reached_t_s - t0 : std::numeric_limits<double>::quiet_NaN();
  m.planned_length_m = r.planned_length_m;
  m.replans = std::max(0, static_cast<int>(r.plans.size()) - 1);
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
  const auto errors = localizationErrors(r);
  for (const auto& d : world.disturbances) {
    double last_bad = -1.0;
    for (const auto& [t, err] : errors) {
      if (t >= d.t_s && t <= d.t_s + 20.0 && err >= 0.02) last_bad = t;
    }
    m.recovery_s.push_back(last_bad < 0.0 ? 0.0 : last_bad - d.t_s);
  }
  m.real_time_factor = r.wall_s > 0.0 ? r.sim_s / r.wall_s : 0.0;
  if (r.planned_length_m > 0.0 && m.reached) {
    m.time_ratio = m.time_to_goal_s / (r.planned_length_m / world.robot.max_wheel_speed_mps);
  }
  return m;
}

std::string toJson(const Metrics& m) {
  std::ostringstream s;
  s << "{\n";
  s << "  \"reached\": " << (m.reached ? "true" : "false") << ",\n";
  s << "  \"time_to_goal_s\": " << number(m.time_to_goal_s) << ",\n";
  s << "  \"path_length_m\": " << number(m.path_length_m) << ",\n";
  s << "  \"planned_length_m\": " << number(m.planned_length_m) << ",\n";
  s << "  \"time_ratio\": " << number(m.time_ratio) << ",\n";
  s << "  \"final_position_error_m\": " << number(m.final_position_error_m) << ",\n";
  s << "  \"min_clearance_m\": " << number(m.min_clearance_m) << ",\n";
  s << "  \"loc_rms_m\": " << number(m.loc_rms_m) << ",\n";
  s << "  \"loc_max_m\": " << number(m.loc_max_m) << ",\n";
  s << "  \"heading_rms_deg\": " << number(m.heading_rms_deg) << ",\n";
  s << "  \"recovery_s\": [";
  for (size_t i = 0; i < m.recovery_s.size(); ++i) s << (i ? ", " : "") << number(m.recovery_s[i]);
  s << "],\n";
  s << "  \"replans\": " << m.replans << ",\n";
  s << "  \"real_time_factor\": " << number(m.real_time_factor) << "\n";
  s << "}\n";
  return s.str();
}

}  // namespace nav_sim
