// The survey's models (survey_model.h) and its options (survey.h).
#include "survey_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <nav_world/common.h>

namespace nav_kalman::survey_model {

using nav_world::wrapPi;

Eigen::Matrix2d rotT(double th) {
  const double c = std::cos(th), s = std::sin(th);
  Eigen::Matrix2d m;
  m << c, s, -s, c;
  return m;
}
Eigen::Matrix2d dRotT(double th) {
  const double c = std::cos(th), s = std::sin(th);
  Eigen::Matrix2d m;
  m << -s, c, -c, -s;
  return m;
}

Odometry::Increment Odometry::between(double t0, double t1, double kl, double kr) const {
  Increment out;
  StateVector x = StateVector::Zero();
  x(kScaleL) = kl;
  x(kScaleR) = kr;
  double a = t0, la = 0, ra = 0;
  angles(a, &la, &ra);
  auto it = std::upper_bound(wheels_.begin(), wheels_.end(), t0,
                             [](double t, const WheelSample& w) { return t < w.t_s; });
  while (a < t1) {
    const double b = (it != wheels_.end() && it->t_s < t1) ? it->t_s : t1;
    double lb = 0, rb = 0;
    angles(b, &lb, &rb);
    OdometryIncrement u;
    u.left_m = o_.wheel_radius_m * (lb - la);
    u.right_m = o_.wheel_radius_m * (rb - ra);
    u.dt_s = b - a;
    const MotionModel m = motionModel(x, u, o_.wheel_base_m);
    const Eigen::Matrix3d F = m.F.topLeftCorner<3, 3>();
    const Eigen::Matrix<double, 3, 2> G = m.G.topRows<3>();
    out.dz_dk = F * out.dz_dk + m.F.block<3, 2>(0, kScaleL);
    const Eigen::Vector2d w(o_.noise.wheel_m2_per_m * std::abs(u.left_m) + o_.noise.wheel_m2,
                            o_.noise.wheel_m2_per_m * std::abs(u.right_m) + o_.noise.wheel_m2);
    out.cov = F * out.cov * F.transpose() + G * w.asDiagonal() * G.transpose();
    // Unmodelled slip while the wheels turn; standing still, the robot stays put (which
    // makes the revolutions of a standstill average each other: stop-and-go drives).
    const double tick = 2.0 * nav_world::kPi / 4096.0 * o_.wheel_radius_m;
    if (std::abs(u.left_m) > tick || std::abs(u.right_m) > tick) {
      out.cov(0, 0) += o_.noise.slip_xy_m2_per_s * u.dt_s;
      out.cov(1, 1) += o_.noise.slip_xy_m2_per_s * u.dt_s;
      out.cov(2, 2) += o_.noise.slip_theta_rad2_per_s * u.dt_s;
    }
    x = m.x;
    a = b;
    la = lb;
    ra = rb;
    if (it != wheels_.end() && it->t_s <= b) ++it;
  }
  out.z = x.head<3>();
  out.cov += 1e-12 * Eigen::Matrix3d::Identity();
  return out;
}

void Odometry::angles(double t, double* l, double* r) const {
  auto hi = std::lower_bound(wheels_.begin(), wheels_.end(), t,
                             [](const WheelSample& w, double v) { return w.t_s < v; });
  if (hi == wheels_.begin()) {
    *l = hi->left_rad;
    *r = hi->right_rad;
    return;
  }
  if (hi == wheels_.end()) {
    *l = wheels_.back().left_rad;
    *r = wheels_.back().right_rad;
    return;
  }
  const auto lo = hi - 1;
  const double f = hi->t_s > lo->t_s ? (t - lo->t_s) / (hi->t_s - lo->t_s) : 0.0;
  *l = lo->left_rad + f * (hi->left_rad - lo->left_rad);
  *r = lo->right_rad + f * (hi->right_rad - lo->right_rad);
}

Eigen::Vector3d compose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double c = std::cos(a.z()), s = std::sin(a.z());
  return {a.x() + c * b.x() - s * b.y(), a.y() + s * b.x() + c * b.y(), wrapPi(a.z() + b.z())};
}

Prediction predict(const Eigen::Vector3d& x, const Eigen::Vector3d& sensor,
                   const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = p - x.head<2>();
  const Eigen::Vector2d u = rotT(x.z()) * d - sensor.head<2>();
  const double r2 = std::max(u.squaredNorm(), 1e-12), r = std::sqrt(r2);
  Prediction out;
  out.range = r;
  out.bearing = std::atan2(u.y(), u.x()) - sensor.z();
  Eigen::Matrix2d du;  // d(range, bearing)/du
  du << u.x() / r, u.y() / r, -u.y() / r2, u.x() / r2;
  out.dp = du * rotT(x.z());
  out.dx.leftCols<2>() = -out.dp;
  out.dx.col(2) = du * (dRotT(x.z()) * d);
  return out;
}

}  // namespace nav_kalman::survey_model

namespace nav_kalman {

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("survey options: " + what);
}

}  // namespace

void SurveyOptions::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  check(finite(wheel_radius_m) && wheel_radius_m > 0.0, "wheel_radius_m must be > 0");
  check(finite(wheel_base_m) && wheel_base_m > 0.0, "wheel_base_m must be > 0");
  check(finite(range_sigma_fraction) && range_sigma_fraction > 0.0,
        "range_sigma_fraction must be > 0");
  check(finite(range_sigma_min_m) && range_sigma_min_m > 0.0, "range_sigma_min_m must be > 0");
  check(finite(bearing_sigma_rad) && bearing_sigma_rad > 0.0, "bearing_sigma_rad must be > 0");
  check(finite(prior_sigma_m) && prior_sigma_m > 0.0, "prior_sigma_m must be > 0");
  check(finite(start_sigma_m) && start_sigma_m > 0.0, "start_sigma_m must be > 0");
  check(finite(start_sigma_rad) && start_sigma_rad > 0.0, "start_sigma_rad must be > 0");
  check(finite(wheel_scale_sigma) && wheel_scale_sigma > 0.0, "wheel_scale_sigma must be > 0");
  check(finite(association_radius_m) && association_radius_m > 0.0,
        "association_radius_m must be > 0");
  check(finite(window_s) && window_s > 0.0, "window_s must be > 0");
  check(finite(huber_sigmas) && huber_sigmas > 0.0, "huber_sigmas must be > 0");
  check(finite(gate_chi2) && gate_chi2 > 0.0, "gate_chi2 must be > 0");
  check(new_min_observations >= 3, "new_min_observations must be >= 3");
  check(finite(new_cluster_radius_m) && new_cluster_radius_m > 0.0,
        "new_cluster_radius_m must be > 0");
  check(max_iterations >= 1, "max_iterations must be >= 1");
}

SurveyOptions surveyOptionsFrom(const LocalizerOptions& l) {
  SurveyOptions o;
  o.wheel_radius_m = l.wheel_radius_m;
  o.wheel_base_m = l.wheel_base_m;
  o.mount = l.mount;
  o.range_sigma_fraction = l.range_sigma_fraction;
  o.range_sigma_min_m = l.range_sigma_min_m;
  o.bearing_sigma_rad = l.bearing_sigma_rad;
  o.noise = l.noise;
  o.wheel_scale_sigma = std::sqrt(l.noise.wheel_scale_initial_var);
  return o;
}

}  // namespace nav_kalman
