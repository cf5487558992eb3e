#include "nav_tangent/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nav_tangent {

Segment Segment::line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Segment s;
  s.type = Type::kLine;
  s.start = a;
  s.end = b;
  return s;
}

Segment Segment::arc(const Eigen::Vector2d& center, double radius, double start_rad,
                     double sweep_rad) {
  Segment s;
  s.type = Type::kArc;
  s.center = center;
  s.radius = radius;
  s.start_rad = start_rad;
  s.sweep_rad = sweep_rad;
  s.start = center + radius * Eigen::Vector2d(std::cos(start_rad), std::sin(start_rad));
  const double end_rad = start_rad + sweep_rad;
  s.end = center + radius * Eigen::Vector2d(std::cos(end_rad), std::sin(end_rad));
  return s;
}

double Segment::length() const {
  return type == Type::kLine ? (end - start).norm() : radius * std::abs(sweep_rad);
}

Eigen::Vector2d Segment::pointAt(double s) const {
  const double len = length();
  if (len <= 0.0) return start;
  const double t = std::clamp(s / len, 0.0, 1.0);
  if (type == Type::kLine) return start + t * (end - start);
  const double a = start_rad + t * sweep_rad;
  return center + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
}

double Path::length() const {
  double total = 0.0;
  for (const auto& s : segments) total += s.length();
  return total;
}

void Path::append(const Path& other) {
  segments.insert(segments.end(), other.segments.begin(), other.segments.end());
}

std::vector<Eigen::Vector2d> Path::sample(double max_spacing_m) const {
  std::vector<Eigen::Vector2d> points;
  if (segments.empty()) return points;
  points.push_back(start());
  for (const auto& seg : segments) {
    const double len = seg.length();
    // A chord never exceeds its arc, so n equal steps of the length suffice for arcs too.
    const int n = std::max(1, static_cast<int>(std::ceil(len / max_spacing_m - 1e-9)));
    for (int i = 1; i <= n; ++i) points.push_back(seg.pointAt(len * i / n));
  }
  return points;
}

double Path::project(const Eigen::Vector2d& p, double s_from_m, double s_to_m) const {
  s_to_m = std::max(s_to_m, s_from_m);
  double best_s = s_from_m;
  double best_d = std::numeric_limits<double>::infinity();
  double s0 = 0.0;
  for (const auto& seg : segments) {
    if (s0 > s_to_m) break;
    const double len = seg.length();
    if (s0 + len >= s_from_m) {
      double local = 0.0;
      if (seg.type == Segment::Type::kLine) {
        const Eigen::Vector2d ab = seg.end - seg.start;
        const double len2 = ab.squaredNorm();
        local = len2 > 0.0 ? std::clamp((p - seg.start).dot(ab) / len2, 0.0, 1.0) * len : 0.0;
      } else {
        // Angle of p from the arc's start, in the arc's direction, clamped to the arc.
        const int s = seg.sweep_rad >= 0.0 ? 1 : -1;
        const double swept = sweepBetween(seg.start_rad, angleOf(p - seg.center), s);
        const double width = std::abs(seg.sweep_rad);
        // Past the end: clamp to whichever end is nearer in angle.
        const double t = swept <= width ? swept : (swept - width < kTwoPi - swept ? width : 0.0);
        local = t * seg.radius;
      }
      local = std::clamp(local, s_from_m - s0, s_to_m - s0);
      const double d = (seg.pointAt(local) - p).norm();
      if (d < best_d) {
        best_d = d;
        best_s = s0 + local;
      }
    }
    s0 += len;
  }
  return best_s;
}

double Path::clearance(const std::vector<Circle>& circles, double s_from_m) const {
  double best = std::numeric_limits<double>::infinity();
  if (segments.empty()) return best;
  // What is left from s_from_m on; at or past the end (the robot at the goal), the end
  // point alone. (This function once picked its first segment by another boundary test
  // than suffix(): a segment ending at s_from_m took front() of an empty path, the
  // Fig. 7 crash.)
  Path rest = suffix(s_from_m);
  if (rest.empty()) rest.segments.push_back(Segment::line(end(), end()));
  for (const auto& part : rest.segments) {
    for (const auto& c : circles) {
      double d = 0.0;
      if (part.type == Segment::Type::kLine) {
        d = pointSegmentDistance(c.center, part.start, part.end) - c.radius;
      } else {
        // Nearest point of an arc to a point: the radial projection when it falls on
        // the arc, else an end point.
        const Eigen::Vector2d v = c.center - part.center;
        d = std::min((part.start - c.center).norm(), (part.end - c.center).norm());
        if (v.norm() > 0.0) {
          const int s = part.sweep_rad >= 0.0 ? 1 : -1;
          if (sweepBetween(part.start_rad, angleOf(v), s) <= std::abs(part.sweep_rad)) {
            d = std::min(d, std::abs(v.norm() - part.radius));
          }
        }
        d -= c.radius;
      }
      best = std::min(best, d);
    }
  }
  return best;
}

Path Path::suffix(double s_m) const {
  Path out;
  double s0 = 0.0;
  for (const auto& seg : segments) {
    const double len = seg.length();
    if (s0 + len > s_m) {
      if (s0 >= s_m) {
        out.segments.push_back(seg);
      } else {
        const double cut = s_m - s0;
        if (seg.type == Segment::Type::kLine) {
          out.segments.push_back(Segment::line(seg.pointAt(cut), seg.end));
        } else {
          const double f = cut / len;
          out.segments.push_back(Segment::arc(seg.center, seg.radius,
                                              seg.start_rad + f * seg.sweep_rad,
                                              (1.0 - f) * seg.sweep_rad));
        }
      }
    }
    s0 += len;
  }
  return out;
}

}  // namespace nav_tangent
