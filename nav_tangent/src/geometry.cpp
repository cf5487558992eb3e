#include "nav_tangent/geometry.h"

#include <algorithm>
#include <cmath>

namespace nav_tangent {

std::optional<Tangent> directedTangent(const Eigen::Vector2d& c1, double r1, int s1,
                                       const Eigen::Vector2d& c2, double r2, int s2) {
  const Eigen::Vector2d delta = c2 - c1;
  const double d = delta.norm();
  if (d <= 0.0) return std::nullopt;
  // (1) Signed offsets of the two centres from the line, along its left normal n.
  const double k = (s2 * r2 - s1 * r1) / d;
  if (std::abs(k) > 1.0) return std::nullopt;
  // (2) n = k D + sqrt(1 - k^2) D_perp (D_perp = D rotated +90 deg).
  const Eigen::Vector2d unit = delta / d;
  const Eigen::Vector2d perp(-unit.y(), unit.x());
  const double m = std::sqrt(std::max(0.0, 1.0 - k * k));
  const Eigen::Vector2d normal = k * unit + m * perp;
  // (3) Tangent points T_i = c_i - s_i r_i n.
  return Tangent{c1 - s1 * r1 * normal, c2 - s2 * r2 * normal};
}

std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> tangentPoints(const Eigen::Vector2d& p,
                                                                         const Circle& circle) {
  const auto ccw = directedTangent(p, 0.0, 1, circle.center, circle.radius, 1);
  const auto cw = directedTangent(p, 0.0, 1, circle.center, circle.radius, -1);
  if (!ccw || !cw) return std::nullopt;
  return std::make_pair(ccw->to, cw->to);
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool segmentEntersCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Circle& circle,
                         double tolerance_m) {
  // Cheap reject on the bounding boxes first: this runs for every candidate edge.
  const double reach = circle.radius - tolerance_m;
  const Eigen::Vector2d& c = circle.center;
  if (std::min(a.x(), b.x()) >= c.x() + reach || std::max(a.x(), b.x()) <= c.x() - reach ||
      std::min(a.y(), b.y()) >= c.y() + reach || std::max(a.y(), b.y()) <= c.y() - reach) {
    return false;
  }
  return pointSegmentDistance(c, a, b) < reach;
}

double sweepBetween(double a, double b, int s) {
  return s > 0 ? wrapTwoPi(b - a) : wrapTwoPi(a - b);
}

std::optional<AngularInterval> boundaryInside(const Circle& on, const Circle& other) {
  const Eigen::Vector2d delta = other.center - on.center;
  const double d = delta.norm();
  const double r = on.radius;
  const double R = other.radius;
  if (d + r <= R) return AngularInterval{0.0, kPi};   // `on` inside `other`
  if (d >= r + R || d + R <= r) return std::nullopt;  // apart, or `other` inside `on`
  // Law of cosines at on.center between the centre line and a crossing point.
  const double cos_half = (d * d + r * r - R * R) / (2.0 * d * r);
  return AngularInterval{angleOf(delta), std::acos(std::clamp(cos_half, -1.0, 1.0))};
}

bool arcOverlaps(double start_rad, double sweep_rad, const AngularInterval& interval,
                 double tolerance_rad) {
  const double half = interval.half_width_rad - tolerance_rad;
  if (half <= 0.0) return false;
  if (interval.half_width_rad >= kPi) return true;
  // Work counter-clockwise from the arc's lower end.
  const double lo = sweep_rad >= 0.0 ? start_rad : start_rad + sweep_rad;
  const double width = std::abs(sweep_rad);
  // Offset of the interval's start from the arc's start, counter-clockwise.
  const double begin = wrapTwoPi(interval.center_rad - half - lo);
  // The interval [begin, begin + 2 half] (mod 2 pi) meets [0, width] when it starts
  // inside the arc or wraps past 2 pi back into it.
  return begin < width || begin + 2.0 * half > kTwoPi;
}

}  // namespace nav_tangent
