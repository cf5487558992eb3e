// The paper's Tangent method as printed (section III.A, eq. 6-11, Fig. 4).
#include <algorithm>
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
  auto x = intersect(in->from, u, out->from, v);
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

/// Greedy leg a -> b: straight if clear, else via the shorter admissible corner around
/// the first blocking obstacle, and on from that corner. When the way to every corner is
/// blocked too, the way to the corner is planned the same way (the paper's robot meets the
/// next obstacle on its way to the corner and restarts from there). `budget` counts the
/// corners left.
bool planLeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<Circle>& circles,
             double tol, int depth, int* budget, std::vector<Eigen::Vector2d>* points, int* stuck) {
  // (1) Eq. 8: if the segment clears every collision circle, go straight.
  const int blocking = firstBlocking(a, b, circles, tol);
  if (blocking < 0) {
    points->push_back(b);
    return true;
  }
  *stuck = blocking;
  if (depth > 16 || *budget <= 0) return false;
  // (2) Eq. 9-11: the corners c1, c2 around it, shorter route R -> c -> G first.
  //     A corner reachable in a straight line goes before one whose way is blocked too.
  struct Option {
    bool reachable;
    double length;
    Eigen::Vector2d corner;
  };
  std::vector<Option> options;
  for (int s : {1, -1}) {
    const auto c = corner(a, b, circles[blocking], s);
    if (!c || insideAny(*c, circles, tol)) continue;
    options.push_back(
        {firstBlocking(a, *c, circles, tol) < 0, (*c - a).norm() + (b - *c).norm(), *c});
  }
  std::sort(options.begin(), options.end(), [](const Option& x, const Option& y) {
    return x.reachable != y.reachable ? x.reachable : x.length < y.length;
  });
  // (3) Drive to the corner and on from there; if that fails, the other corner.
  for (const auto& option : options) {
    const size_t mark = points->size();
    const int budget_before = *budget;
    --*budget;
    if (planLeg(a, option.corner, circles, tol, depth + 1, budget, points, stuck) &&
        planLeg(option.corner, b, circles, tol, depth + 1, budget, points, stuck)) {
      return true;
    }
    points->resize(mark);
    *budget = budget_before - 1;
  }
  return false;
}

}  // namespace

PlanResult planPaper(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     const std::vector<Circle>& circles, double tolerance_m, int max_corners) {
  PlanResult result;
  std::vector<Eigen::Vector2d> points{start};
  int budget = max_corners;
  int stuck = -1;
  if (!planLeg(start, goal, circles, tolerance_m, 0, &budget, &points, &stuck)) {
    std::ostringstream msg;
    msg << "paper method: no admissible corner route around obstacle " << stuck << " at ("
        << circles[stuck].center.x() << ", " << circles[stuck].center.y() << ") within "
        << max_corners << " corners";
    result.status = PlanStatus::kNoCorner;
    result.message = msg.str();
    return result;
  }
  for (size_t i = 1; i < points.size(); ++i) {
    result.path.segments.push_back(Segment::line(points[i - 1], points[i]));
  }
  return result;
}

}  // namespace nav_tangent
