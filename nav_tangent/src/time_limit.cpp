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
  double curvature_radpm = 0.0;  ///< |1/R| of the interval before this station
  double turn_rad = 0.0;         ///< > 0: stop here and turn by this much
};

/// The centre's speed and acceleration limits under curvature k: the outer wheel runs
/// (1 + b k / 2) times the centre.
double wheelFactor(double k, const MotionLimits& l) { return 1.0 + l.wheel_base_m * k / 2.0; }

/// Rest to rest through the stations: the forward pass (accelerate) and the backward pass
/// (brake), each interval's speed and acceleration limited by its curvature; stops at the
/// first and last station and at every turn; the turns' own time added.
double profileTime(const std::vector<Station>& st, const MotionLimits& l) {
  const size_t n = st.size();
  if (n < 2) return 0.0;
  std::vector<double> cap(n, 0.0);  // the speed limit at each station
  for (size_t i = 0; i < n; ++i) {
    double c = l.max_wheel_speed_mps;
    if (i > 0) c = std::min(c, l.max_wheel_speed_mps / wheelFactor(st[i].curvature_radpm, l));
    if (i + 1 < n) {
      c = std::min(c, l.max_wheel_speed_mps / wheelFactor(st[i + 1].curvature_radpm, l));
    }
    if (i == 0 || i + 1 == n || st[i].turn_rad > 0.0) c = 0.0;
    cap[i] = c;
  }
  auto accel = [&](size_t i) {  // of the interval i-1 -> i
    return l.max_wheel_accel_mps2 / wheelFactor(st[i].curvature_radpm, l);
  };
  std::vector<double> v = cap;
  for (size_t i = 1; i < n; ++i) {
    const double ds = st[i].s_m - st[i - 1].s_m;
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + 2.0 * accel(i) * ds));
  }
  for (size_t i = n - 1; i-- > 0;) {
    const double ds = st[i + 1].s_m - st[i].s_m;
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2.0 * accel(i + 1) * ds));
  }
  double t = 0.0;
  for (size_t i = 1; i < n; ++i) {
    const double ds = st[i].s_m - st[i - 1].s_m;
    // Constant acceleration between stations: the mean speed is the mean of the ends.
    if (ds > 0.0) t += 2.0 * ds / std::max(v[i - 1] + v[i], 1e-12);
    t += turnInPlaceTime(st[i].turn_rad, l);
  }
  return t;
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
      const double jump =
          std::abs(nav_world::wrapPi(headingOf(seg, false) - headingOf(*prev, true)));
      if (jump > 1e-6) st.back().turn_rad = jump;
    }
    const double k = seg.type == Segment::Type::kArc ? 1.0 / seg.radius : 0.0;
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
                   double corner_rad) {
  limits.validate();
  // Drop repeated points: they carry no direction.
  std::vector<Eigen::Vector2d> p;
  for (const auto& q : points) {
    if (p.empty() || (q - p.back()).norm() > 1e-9) p.push_back(q);
  }
  if (p.size() < 2) return 0.0;
  const size_t n = p.size();
  std::vector<double> turn(n, 0.0), curvature(n, 0.0);  // at each inner point
  for (size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
    turn[i] = std::abs(nav_world::wrapPi(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x())));
    // The circle through three points: k = 2 sin(turn) / |p[i+1] - p[i-1]|.
    curvature[i] = 2.0 * std::sin(turn[i]) / (p[i + 1] - p[i - 1]).norm();
  }
  std::vector<Station> st(n);
  for (size_t i = 1; i < n; ++i) {
    st[i].s_m = st[i - 1].s_m + (p[i] - p[i - 1]).norm();
    // An interval on an arc: the curvature of its ends that are not corners.
    double k = 0.0;
    if (turn[i - 1] <= corner_rad) k = std::max(k, curvature[i - 1]);
    if (turn[i] <= corner_rad) k = std::max(k, curvature[i]);
    st[i].curvature_radpm = k;
    if (turn[i] > corner_rad) st[i].turn_rad = turn[i];
  }
  return profileTime(st, limits);
}

}  // namespace nav_tangent
