// The paper's Tangent method as printed (section III.A, eq. 6-11, Fig. 4).
#include <cmath>
#include <limits>
#include <sstream>

#include "nav_tangent/planner.h"

namespace nav_tangent {
namespace {

/// Index of the circle that blocks segment ab nearest to a (eq. 8: d <= r_B + r_R),
/// or -1 when ab clears every circle.
int firstBlocking(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                  const std::vector<Circle>& circles, double tol) {
  int best = -1;
  double best_t = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  for (size_t i = 0; i < circles.size(); ++i) {
    if (!segmentEntersCircle(a, b, circles[i], tol)) continue;
    const double t = len2 > 0.0 ? (circles[i].center - a).dot(ab) / len2 : 0.0;
    if (t < best_t) {
      best_t = t;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// Intersection of the lines p + t u and q + w v; nullopt when (nearly) parallel.
std::optional<Eigen::Vector2d> intersect(const Eigen::Vector2d& p, const Eigen::Vector2d& u,
                                         const Eigen::Vector2d& q, const Eigen::Vector2d& v) {
  const double den = u.x() * v.y() - u.y() * v.x();
  if (std::abs(den) < 1e-12 * u.norm() * v.norm()) return std::nullopt;
  const Eigen::Vector2d w = q - p;
  const double t = (w.x() * v.y() - w.y() * v.x()) / den;
  return p + t * u;
}

/// The corner c_s of side s (+1: pass the circle keeping it on the left): where the
/// tangent from R (eq. 10) and the tangent to G (eq. 11) on that side meet. The corner
/// must lie beyond both tangent points, else that side has no corner.
std::optional<Eigen::Vector2d> corner(const Eigen::Vector2d& r, const Eigen::Vector2d& g,
                                      const Circle& c, int s) {
  const auto in = directedTangent(r, 0.0, 1, c.center, c.radius, s);
  const auto out = directedTangent(c.center, c.radius, s, g, 0.0, 1);
  if (!in || !out) return std::nullopt;
  const Eigen::Vector2d u = in->to - in->from;
  const Eigen::Vector2d v = out->to - out->from;
  if (u.norm() <= 0.0 || v.norm() <= 0.0) return std::nullopt;
  const auto x = intersect(in->from, u, out->from, v);
  if (!x) return std::nullopt;
  // Beyond the arrival point along the first tangent, before the departure on the second.
  if ((*x - in->to).dot(u) < -1e-12 || (*x - out->from).dot(v) > 1e-12) return std::nullopt;
  return x;
}

bool insideAny(const Eigen::Vector2d& p, const std::vector<Circle>& circles, double tol) {
  for (const auto& c : circles) {
    if ((p - c.center).norm() < c.radius - tol) return true;
  }
  return false;
}

}  // namespace

PlanResult planPaper(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m, int max_corners) {
  PlanResult result;
  Eigen::Vector2d pos = start;
  for (int corners = 0; corners <= max_corners; ++corners) {
    // (1) Eq. 8: if RG clears every collision circle, go straight.
    const int b = firstBlocking(pos, goal, circles, tolerance_m);
    if (b < 0) {
      result.path.segments.push_back(Segment::line(pos, goal));
      return result;
    }
    // (2) Eq. 9-11: the corners c1, c2 around the first blocking obstacle; take the
    //     shorter route R -> c -> G whose corner is admissible: outside every circle and
    //     reachable in a straight line (the paper's robot would meet any other obstacle on
    //     R -> c and restart from there; offline, such a corner is not taken).
    std::optional<Eigen::Vector2d> best;
    double best_len = std::numeric_limits<double>::infinity();
    for (int s : {1, -1}) {
      const auto c = corner(pos, goal, circles[b], s);
      if (!c || insideAny(*c, circles, tolerance_m)) continue;
      if (firstBlocking(pos, *c, circles, tolerance_m) >= 0) continue;
      const double len = (*c - pos).norm() + (goal - *c).norm();
      if (len < best_len) {
        best_len = len;
        best = c;
      }
    }
    if (!best) {
      std::ostringstream msg;
      msg << "paper method: no admissible corner around obstacle " << b << " at ("
          << circles[b].center.x() << ", " << circles[b].center.y() << ")";
      result.status = PlanStatus::kNoCorner;
      result.message = msg.str();
      result.path = Path{};
      return result;
    }
    // (3) Drive to the corner and repeat from there.
    result.path.segments.push_back(Segment::line(pos, *best));
    pos = *best;
  }
  result.status = PlanStatus::kNoCorner;
  result.message = "paper method: no straight run to the goal after " +
                   std::to_string(max_corners) + " corners";
  result.path = Path{};
  return result;
}

}  // namespace nav_tangent
