#include "nav_tangent/time_limit.h"

#include <nav_world/common.h>

#include <algorithm>
#include <cmath>

namespace nav_tangent {
namespace {

/// A station of the speed profile: where it is along the path, the curvature of the
/// interval that ends at it (from the previous station), and the turn on the spot there.
struct Station {
  double s_m = 0.0;
  double curvature_radpm = 0.0;  ///< signed 1/R of the interval before this station
  double turn_rad = 0.0;         ///< signed; non-zero: stop here and turn by this much
};

/// The centre's speed and acceleration limits under curvature k: the outer wheel runs
/// (1 + b |k| / 2) times the centre.
double wheelFactor(double k, const MotionLimits& l) {
  return 1.0 + l.wheel_base_m * std::abs(k) / 2.0;
}

/// The fastest speeds at the stations: the forward pass (accelerate from v_start) and
/// the backward pass (brake to rest at the end), each interval's speed and acceleration
/// limited by its curvature; stops at every turn.
std::vector<double> stationSpeeds(const std::vector<Station>& st, const MotionLimits& l,
                                  double v_start, bool accelerate = true) {
  const size_t n = st.size();
  std::vector<double> v(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    double c = l.max_wheel_speed_mps;
    if (i > 0) c = std::min(c, l.max_wheel_speed_mps / wheelFactor(st[i].curvature_radpm, l));
    if (i + 1 < n) {
      c = std::min(c, l.max_wheel_speed_mps / wheelFactor(st[i + 1].curvature_radpm, l));
    }
    if (i + 1 == n || st[i].turn_rad != 0.0) c = 0.0;
    if (i == 0) c = std::min(c, std::max(0.0, v_start));
    v[i] = c;
  }
  auto accel = [&](size_t i) {  // of the interval i-1 -> i
    return l.max_wheel_accel_mps2 / wheelFactor(st[i].curvature_radpm, l);
  };
  for (size_t i = 1; accelerate && i < n; ++i) {
    const double ds = st[i].s_m - st[i - 1].s_m;
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * accel(i) * ds));
  }
  for (size_t i = n - 1; i-- > 0;) {
    const double ds = st[i + 1].s_m - st[i].s_m;
    // From the start speed on, braking harder than the limit is not possible: the first
    // station keeps v_start (the controller brakes at the limit from there).
    if (i > 0) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * accel(i + 1) * ds));
  }
  return v;
}

/// The fastest time over ds from speed v0 to v1 with acceleration a and speed cap:
/// accelerate to the peak the distance allows (at most the cap), cruise, brake. (Two
/// stops close together, as a replan can leave, are not crossed at "the mean of 0 and 0".)
double intervalTime(double ds, double v0, double v1, double a, double cap) {
  if (ds <= 0.0) return 0.0;
  const double peak =
      std::max({std::min(cap, std::sqrt((2.0 * a * ds + v0 * v0 + v1 * v1) / 2.0)), v0, v1});
  if (peak <= 0.0) return 0.0;
  const double ramps_m = (2.0 * peak * peak - v0 * v0 - v1 * v1) / (2.0 * a);
  return (2.0 * peak - v0 - v1) / a + std::max(0.0, ds - ramps_m) / peak;
}

/// Rest to rest through the stations, the turns' own time added.
double profileTime(const std::vector<Station>& st, const MotionLimits& l) {
  if (st.size() < 2) return 0.0;
  const std::vector<double> v = stationSpeeds(st, l, 0.0);
  double t = 0.0;
  for (size_t i = 1; i < st.size(); ++i) {
    const double factor = wheelFactor(st[i].curvature_radpm, l);
    t += intervalTime(st[i].s_m - st[i - 1].s_m, v[i - 1], v[i], l.max_wheel_accel_mps2 / factor,
                      l.max_wheel_speed_mps / factor);
    t += turnInPlaceTime(st[i].turn_rad, l);
  }
  return t;
}

/// Stations at a path's points: each point's heading change and the curvature of the
/// circle through it and its neighbours; above corner_rad a corner.
std::vector<Station> pointStations(const std::vector<Eigen::Vector2d>& points, double corner_rad,
                                   const std::vector<size_t>& joins = {}) {
  std::vector<Eigen::Vector2d> p;  // without repeated points: they carry no direction
  std::vector<bool> join;          // of p
  for (size_t k = 0; k < points.size(); ++k) {
    const bool is_join = std::find(joins.begin(), joins.end(), k) != joins.end();
    if (p.empty() || (points[k] - p.back()).norm() > 1e-9) {
      p.push_back(points[k]);
      join.push_back(is_join);
    } else if (is_join) {
      join.back() = true;
    }
  }
  if (p.size() < 2) return {};
  const size_t n = p.size();
  std::vector<double> turn(n, 0.0), curvature(n, 0.0);  // at each inner point, signed
  const auto heading = [&](size_t from) {
    const Eigen::Vector2d d = p[from + 1] - p[from];
    return std::atan2(d.y(), d.x());
  };
  for (size_t i = 1; i + 1 < n; ++i) {
    if (join[i]) {
      // A junction (its run of join points, i to j): no bend, and no corner unless the
      // heading across it, from the piece before to the piece after, changes by more than
      // corner_rad: a replan that turned the robot where it stood (at a waypoint's stop).
      size_t j = i;
      while (j + 1 < n && join[j + 1]) ++j;
      if (j + 1 < n) {
        const double across = nav_world::wrapPi(heading(j) - heading(i - 1));
        if (std::abs(across) > corner_rad) turn[i] = across;
      }
      i = j;
      continue;
    }
    turn[i] = nav_world::wrapPi(heading(i) - heading(i - 1));
    // The circle through three points: k = 2 sin(turn) / |p[i+1] - p[i-1]|.
    curvature[i] = 2.0 * std::sin(turn[i]) / (p[i + 1] - p[i - 1]).norm();
  }
  std::vector<Station> st(n);
  for (size_t i = 1; i < n; ++i) {
    st[i].s_m = st[i - 1].s_m + (p[i] - p[i - 1]).norm();
    // An interval on an arc: the curvature of its end that is no corner and bends most.
    double k = 0.0;
    for (const size_t e : {i - 1, i}) {
      if (std::abs(turn[e]) <= corner_rad && std::abs(curvature[e]) > std::abs(k)) {
        k = curvature[e];
      }
    }
    st[i].curvature_radpm = k;
    if (std::abs(turn[i]) > corner_rad) st[i].turn_rad = turn[i];
  }
  return st;
}

/// The heading of a segment at its start (at_end false) or its end.
double headingOf(const Segment& seg, bool at_end) {
  if (seg.type == Segment::Type::kLine) {
    const Eigen::Vector2d d = seg.end - seg.start;
    return std::atan2(d.y(), d.x());
  }
  const double a = seg.start_rad + (at_end ? seg.sweep_rad : 0.0);
  return a + (seg.sweep_rad >= 0.0 ? nav_world::kPi / 2 : -nav_world::kPi / 2);
}

}  // namespace

void MotionLimits::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw nav_world::ConfigError(std::string("MotionLimits: ") + name + " must be > 0");
    }
  };
  positive(wheel_base_m, "wheel_base_m");
  positive(max_wheel_speed_mps, "max_wheel_speed_mps");
  positive(max_wheel_accel_mps2, "max_wheel_accel_mps2");
}

double turnInPlaceTime(double angle_rad, const MotionLimits& l) {
  const double a = std::abs(angle_rad);
  if (a <= 0.0) return 0.0;
  // The wheels at +-v: omega = 2 v / b, so omega and its rate are limited by 2 v_max / b
  // and 2 a_max / b. Bang-bang, with a cruise when the angle allows it.
  const double w = 2.0 * l.max_wheel_speed_mps / l.wheel_base_m;
  const double alpha = 2.0 * l.max_wheel_accel_mps2 / l.wheel_base_m;
  if (a >= w * w / alpha) return a / w + w / alpha;
  return 2.0 * std::sqrt(a / alpha);
}

double minimumTime(const Path& path, const MotionLimits& limits, double ds_m) {
  limits.validate();
  if (!(ds_m > 0.0)) throw nav_world::ConfigError("minimumTime: ds_m must be > 0");
  std::vector<Station> st{Station{}};
  double s0 = 0.0;
  const Segment* prev = nullptr;  // the last piece of non-zero length
  for (const auto& seg : path.segments) {
    const double len = seg.length();
    if (len <= 0.0) continue;
    if (prev != nullptr) {
      // The heading jump from the previous piece: a stop and a turn at its end.
      const double jump = nav_world::wrapPi(headingOf(seg, false) - headingOf(*prev, true));
      if (std::abs(jump) > 1e-6) st.back().turn_rad = jump;
    }
    const double k = seg.type != Segment::Type::kArc ? 0.0
                     : seg.sweep_rad >= 0.0          ? 1.0 / seg.radius
                                                     : -1.0 / seg.radius;
    const int steps = std::max(1, static_cast<int>(std::ceil(len / ds_m)));
    for (int i = 1; i <= steps; ++i) {
      Station station;
      station.s_m = s0 + len * i / steps;
      station.curvature_radpm = k;
      st.push_back(station);
    }
    s0 += len;
    prev = &seg;
  }
  return profileTime(st, limits);
}

double minimumTime(const std::vector<Eigen::Vector2d>& points, const MotionLimits& limits,
                   double corner_rad, const std::vector<size_t>& joins) {
  limits.validate();
  return profileTime(pointStations(points, corner_rad, joins), limits);
}

std::vector<ProfilePoint> speedProfile(const std::vector<Eigen::Vector2d>& points,
                                       const MotionLimits& limits, double corner_rad,
                                       double v_start_mps, bool accelerate) {
  limits.validate();
  const auto st = pointStations(points, corner_rad);
  if (st.empty()) return {};
  const auto v = stationSpeeds(st, limits, v_start_mps, accelerate);
  std::vector<ProfilePoint> out(st.size());
  for (size_t i = 0; i < st.size(); ++i) {
    out[i].s_m = st[i].s_m;
    out[i].speed_mps = v[i];
    out[i].curvature_radpm = i + 1 < st.size() ? st[i + 1].curvature_radpm : 0.0;
    out[i].turn_rad = st[i].turn_rad;
  }
  return out;
}

}  // namespace nav_tangent
