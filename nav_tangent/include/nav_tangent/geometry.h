// Plane geometry of the Tangent method: circles, directed tangents, clearance.
//
// Everything is in one plane frame (the map frame in the stack), metres and radians.
// Orientation convention: a path goes around a circle counter-clockwise (s = +1, the
// circle on the path's left) or clockwise (s = -1, the circle on its right).
#pragma once

#include <Eigen/Core>

#include <optional>

#include <nav_world/common.h>

namespace nav_tangent {

using nav_world::kPi;
using nav_world::kTwoPi;
using nav_world::wrapTwoPi;

/// A collision circle: an obstacle inflated by r_B + r_R (paper eq. 9).
struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< m, > 0
};

/// A directed tangent segment from `from` to `to`.
struct Tangent {
  Eigen::Vector2d from;
  Eigen::Vector2d to;
  double length() const { return (to - from).norm(); }
};

/// Angle of v in (-pi, pi].
inline double angleOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

/// The directed line tangent to circle 1 (centre c1, radius r1 >= 0) and circle 2,
/// leaving circle 1 with orientation s1 and arriving on circle 2 with orientation s2
/// (s = +1: circle on the left of the direction of travel). A radius of 0 makes that
/// end a point (its orientation is then irrelevant). s1 == s2 gives an outer tangent,
/// s1 != s2 an inner one. Returns nullopt when that tangent does not exist (inner
/// tangent of overlapping circles, any tangent when one circle contains the other,
/// a point inside the circle).
///
/// Derivation: with direction u and its left normal n, the tangent points are
/// T1 = c1 - s1 r1 n and T2 = c2 - s2 r2 n; T2 - T1 parallel to u requires
/// (c2 - c1) . n = s2 r2 - s1 r1 =: k d, so n = k D + sqrt(1 - k^2) D_perp with D the
/// unit vector from c1 to c2; the positive root makes u point from c1 towards c2.
std::optional<Tangent> directedTangent(const Eigen::Vector2d& c1, double r1, int s1,
                                       const Eigen::Vector2d& c2, double r2, int s2);

/// Both tangent points on `circle` seen from point p (paper eq. 10), [0] arriving
/// counter-clockwise and [1] clockwise; nullopt when p is strictly inside.
std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> tangentPoints(const Eigen::Vector2d& p,
                                                                         const Circle& circle);

/// Distance from point p to the segment ab (paper eq. 8 for the infinite line).
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

/// True when segment ab enters the open disk of `circle` by more than tolerance_m.
bool segmentEntersCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Circle& circle,
                         double tolerance_m);

/// Sweep (>= 0, < 2 pi) from angle a to angle b going with orientation s.
double sweepBetween(double a, double b, int s);

/// The angular interval of circle `on`'s boundary that lies strictly inside `other`:
/// centre angle and half width (0 .. pi). nullopt when the boundaries do not cross and
/// `on` is not inside `other`; half width pi when `on` lies entirely inside `other`.
struct AngularInterval {
  double center_rad = 0.0;
  double half_width_rad = 0.0;
};
std::optional<AngularInterval> boundaryInside(const Circle& on, const Circle& other);

/// True when the arc of `circle` starting at angle start_rad and sweeping sweep_rad
/// (signed: + counter-clockwise) overlaps the interval by more than tolerance_rad.
bool arcOverlaps(double start_rad, double sweep_rad, const AngularInterval& interval,
                 double tolerance_rad);

}  // namespace nav_tangent
