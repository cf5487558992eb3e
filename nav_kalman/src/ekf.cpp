#include "nav_kalman/ekf.h"

#include <Eigen/Dense>

#include <cmath>

namespace nav_kalman {
namespace {
using nav_world::kPi;

/// Measurement model of a reflector at map position m: z = h(s) = (range, bearing) with
/// p_s = p + R(theta) t (the mount offset t), range = |m - p_s|,
/// bearing = atan2(m - p_s) - theta - mount yaw; and H = dh/ds.
struct ReflectorModel {
  bool ok = false;
  Eigen::Vector2d z = Eigen::Vector2d::Zero();
  Eigen::Matrix<double, 2, 5> H = Eigen::Matrix<double, 2, 5>::Zero();
};

ReflectorModel reflectorModel(const Vector5& x, const Eigen::Vector2d& m, const Mount& mount) {
  ReflectorModel out;
  const double c = std::cos(x(kTheta)), s = std::sin(x(kTheta));
  const Eigen::Vector2d ps(x(kX) + c * mount.x_m - s * mount.y_m,
                           x(kY) + s * mount.x_m + c * mount.y_m);
  const Eigen::Vector2d dps_dtheta(-s * mount.x_m - c * mount.y_m, c * mount.x_m - s * mount.y_m);
  const Eigen::Vector2d d = m - ps;
  const double q = d.squaredNorm();
  if (!(q > 1e-6)) return out;  // the reflector at the sensor: no direction
  const double r = std::sqrt(q);
  out.z << r, wrapPi(std::atan2(d.y(), d.x()) - x(kTheta) - mount.yaw_rad);
  out.H(0, kX) = -d.x() / r;
  out.H(0, kY) = -d.y() / r;
  out.H(0, kTheta) = -d.dot(dps_dtheta) / r;
  out.H(1, kX) = d.y() / q;
  out.H(1, kY) = -d.x() / q;
  out.H(1, kTheta) = (-d.x() * dps_dtheta.y() + d.y() * dps_dtheta.x()) / q - 1.0;
  out.ok = true;
  return out;
}

}  // namespace

void Ekf::reset(const Vector5& state, const Matrix5& covariance) {
  x_ = state;
  x_(kTheta) = wrapPi(x_(kTheta));
  P_ = 0.5 * (covariance + covariance.transpose());
}

void Ekf::predict(const OdometryIncrement& u, double wheel_base_m, const NoiseModel& noise) {
  // (1) Motion of the midpoint between the wheels (paper eq. 3-5, exact for a constant
  //     curvature over the step to second order): ds = (dL + dR) / 2, dtheta = (dR - dL) / b.
  const double ds = 0.5 * (u.left_m + u.right_m);
  const double dtheta = (u.right_m - u.left_m) / wheel_base_m;
  const double phi = x_(kTheta) + 0.5 * dtheta;
  const double c = std::cos(phi), s = std::sin(phi);

  // (2) Jacobian of f with respect to the state: F = df/ds. v and omega are replaced by
  //     the wheel velocities (input), so their rows are zero.
  Matrix5 F = Matrix5::Identity();
  F(kX, kTheta) = -ds * s;
  F(kY, kTheta) = ds * c;
  F(kV, kV) = 0.0;
  F(kOmega, kOmega) = 0.0;

  // (3) Jacobian with respect to the wheel distances (dL, dR), and their variances
  //     growing with the distance each wheel rolled.
  Eigen::Matrix<double, 5, 2> G = Eigen::Matrix<double, 5, 2>::Zero();
  const double k = ds / (2.0 * wheel_base_m);
  G(kX, 0) = 0.5 * c + k * s;
  G(kX, 1) = 0.5 * c - k * s;
  G(kY, 0) = 0.5 * s - k * c;
  G(kY, 1) = 0.5 * s + k * c;
  G(kTheta, 0) = -1.0 / wheel_base_m;
  G(kTheta, 1) = 1.0 / wheel_base_m;
  const Eigen::Vector2d wheel_var(noise.wheel_m2_per_m * std::abs(u.left_m) + noise.wheel_m2,
                                  noise.wheel_m2_per_m * std::abs(u.right_m) + noise.wheel_m2);

  Matrix5 Q = G * wheel_var.asDiagonal() * G.transpose();
  const double dt = std::max(0.0, u.dt_s);
  Q(kX, kX) += noise.slip_xy_m2_per_s * dt;
  Q(kY, kY) += noise.slip_xy_m2_per_s * dt;
  Q(kTheta, kTheta) += noise.slip_theta_rad2_per_s * dt;
  Q(kV, kV) += noise.velocity_m2ps2;
  Q(kOmega, kOmega) += noise.omega_rad2ps2;

  // (4) s' = f(s, u); P' = F P F' + Q.
  x_(kX) += ds * c;
  x_(kY) += ds * s;
  x_(kTheta) = wrapPi(x_(kTheta) + dtheta);
  x_(kV) = u.v_mps;
  x_(kOmega) = u.omega_radps;
  P_ = F * P_ * F.transpose() + Q;
  P_ = 0.5 * (P_ + P_.transpose());
}

void Ekf::predictReflector(const Eigen::Vector2d& reflector, const Mount& mount,
                           double range_sigma_m, double bearing_sigma_rad, Eigen::Vector2d* z,
                           Eigen::Matrix2d* S) const {
  const ReflectorModel model = reflectorModel(x_, reflector, mount);
  *z = model.z;
  if (S) {
    *S = model.H * P_ * model.H.transpose();
    (*S)(0, 0) += range_sigma_m * range_sigma_m;
    (*S)(1, 1) += bearing_sigma_rad * bearing_sigma_rad;
    if (!model.ok) *S = Eigen::Matrix2d::Identity() * 1e12;  // never associated
  }
}

template <int M>
Correction Ekf::apply(const Eigen::Matrix<double, M, 1>& nu, const Eigen::Matrix<double, M, 5>& H,
                      const Eigen::Matrix<double, M, M>& R, double gate_chi2) {
  Correction out;
  // (5) Innovation covariance S = H P H' + R and the chi-square gate on nu' S^-1 nu.
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::LDLT<Eigen::Matrix<double, M, M>> ldlt(S);
  if (ldlt.info() != Eigen::Success || !nu.allFinite()) return out;
  out.mahalanobis2 = nu.dot(ldlt.solve(nu));
  out.innovation.head(M) = nu;
  if (!(out.mahalanobis2 <= gate_chi2)) return out;
  // (6) Gain K = P H' S^-1; s += K nu; Joseph form P = (I - K H) P (I - K H)' + K R K'.
  const Eigen::Matrix<double, 5, M> K = ldlt.solve(H * P_).transpose();
  const Vector5 x_new = x_ + K * nu;
  const Matrix5 IKH = Matrix5::Identity() - K * H;
  const Matrix5 P_new = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  if (!x_new.allFinite() || !P_new.allFinite()) return out;  // keep the last good state
  x_ = x_new;
  x_(kTheta) = wrapPi(x_(kTheta));
  P_ = 0.5 * (P_new + P_new.transpose());
  out.applied = true;
  return out;
}

Correction Ekf::correctReflector(const Eigen::Vector2d& reflector, double range_m,
                                 double bearing_rad, double range_sigma_m, double bearing_sigma_rad,
                                 const Mount& mount, double gate_chi2) {
  // (4) Innovation nu = z - h(s), the bearing wrapped.
  const ReflectorModel model = reflectorModel(x_, reflector, mount);
  if (!model.ok) return {};
  const Eigen::Vector2d nu(range_m - model.z(0), wrapPi(bearing_rad - model.z(1)));
  Eigen::Matrix2d R = Eigen::Matrix2d::Zero();
  R(0, 0) = range_sigma_m * range_sigma_m;
  R(1, 1) = bearing_sigma_rad * bearing_sigma_rad;
  return apply<2>(nu, model.H, R, gate_chi2);
}

Correction Ekf::correctSensorPose(const Eigen::Vector3d& sensor_pose,
                                  const Eigen::Matrix3d& covariance, const Mount& mount,
                                  double gate_chi2) {
  const double c = std::cos(x_(kTheta)), s = std::sin(x_(kTheta));
  Eigen::Matrix<double, 3, 5> H = Eigen::Matrix<double, 3, 5>::Zero();
  H(0, kX) = 1.0;
  H(1, kY) = 1.0;
  H(0, kTheta) = -s * mount.x_m - c * mount.y_m;
  H(1, kTheta) = c * mount.x_m - s * mount.y_m;
  H(2, kTheta) = 1.0;
  const Eigen::Vector3d h(x_(kX) + c * mount.x_m - s * mount.y_m,
                          x_(kY) + s * mount.x_m + c * mount.y_m, x_(kTheta) + mount.yaw_rad);
  Eigen::Vector3d nu = sensor_pose - h;
  nu(2) = wrapPi(nu(2));
  return apply<3>(nu, H, covariance, gate_chi2);
}

Vector5 Ekf::predictAhead(double dt_s) const {
  Vector5 out = x_;
  const double dtheta = x_(kOmega) * dt_s;
  const double phi = x_(kTheta) + 0.5 * dtheta;
  out(kX) += x_(kV) * dt_s * std::cos(phi);
  out(kY) += x_(kV) * dt_s * std::sin(phi);
  out(kTheta) = wrapPi(x_(kTheta) + dtheta);
  return out;
}

}  // namespace nav_kalman
