#include "nav_kalman/ekf.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace nav_kalman {

MotionModel motionModel(const StateVector& x, const OdometryIncrement& u, double wheel_base_m) {
  // Paper eq. 3-5, exact for a constant curvature over the step to second order, on the
  // wheels' true distances.
  const double gl = 1.0 + x(kScaleL), gr = 1.0 + x(kScaleR);
  const double dl = gl * u.left_m, dr = gr * u.right_m;
  const double ds = 0.5 * (dl + dr);
  const double dtheta = (dr - dl) / wheel_base_m;
  const double phi = x(kTheta) + 0.5 * dtheta;
  const double c = std::cos(phi), s = std::sin(phi);
  MotionModel out;
  out.x = x;
  out.x(kX) += ds * c;
  out.x(kY) += ds * s;
  out.x(kTheta) = wrapPi(x(kTheta) + dtheta);
  out.x(kV) = u.v_mps;
  out.x(kOmega) = u.omega_radps;
  // d(x, y, theta)/d(dL', dR') (phi moves with dtheta as well).
  const double k = ds / (2.0 * wheel_base_m);
  Eigen::Matrix<double, 3, 2> D;
  D << 0.5 * c + k * s, 0.5 * c - k * s, 0.5 * s - k * c, 0.5 * s + k * c, -1.0 / wheel_base_m,
      1.0 / wheel_base_m;
  // F = df/ds. v and omega are replaced by the wheel velocities (input): their rows are 0;
  // the scales enter through the true distances (dL'/dk_L = dL).
  out.F(kX, kTheta) = -ds * s;
  out.F(kY, kTheta) = ds * c;
  out.F(kV, kV) = 0.0;
  out.F(kOmega, kOmega) = 0.0;
  out.F.block<3, 1>(kX, kScaleL) = D.col(0) * u.left_m;
  out.F.block<3, 1>(kX, kScaleR) = D.col(1) * u.right_m;
  // G = df/d(dL, dR), the reported distances.
  out.G.block<3, 1>(kX, 0) = D.col(0) * gl;
  out.G.block<3, 1>(kX, 1) = D.col(1) * gr;
  return out;
}

ReflectorModel reflectorModel(const StateVector& x, const Eigen::Vector2d& m, const Mount& mount) {
  // p_s = p + R(theta) t (the mount offset t), range = |m - p_s|,
  // bearing = atan2(m - p_s) - theta - mount yaw.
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

Eigen::Vector3d basePoseFromSensor(const Eigen::Vector3d& sensor, const Mount& mount) {
  const double theta = wrapPi(sensor(2) - mount.yaw_rad);
  const double c = std::cos(theta), s = std::sin(theta);
  return {sensor(0) - (c * mount.x_m - s * mount.y_m), sensor(1) - (s * mount.x_m + c * mount.y_m),
          theta};
}

SensorPoseModel sensorPoseModel(const StateVector& x, const Mount& mount) {
  const double c = std::cos(x(kTheta)), s = std::sin(x(kTheta));
  SensorPoseModel out;
  out.h << x(kX) + c * mount.x_m - s * mount.y_m, x(kY) + s * mount.x_m + c * mount.y_m,
      x(kTheta) + mount.yaw_rad;
  out.H(0, kX) = 1.0;
  out.H(1, kY) = 1.0;
  out.H(0, kTheta) = -s * mount.x_m - c * mount.y_m;
  out.H(1, kTheta) = c * mount.x_m - s * mount.y_m;
  out.H(2, kTheta) = 1.0;
  return out;
}

void Ekf::reset(const StateVector& state, const StateMatrix& covariance) {
  x_ = state;
  x_(kTheta) = wrapPi(x_(kTheta));
  P_ = 0.5 * (covariance + covariance.transpose());
}

void Ekf::predict(const OdometryIncrement& u, double wheel_base_m, const NoiseModel& noise) {
  // (1) s' = f(s, u) with F = df/ds and G = df/d(dL, dR) (motionModel).
  const MotionModel model = motionModel(x_, u, wheel_base_m);
  // (2) The wheel distances' variances grow with the distance each wheel rolled; the
  //     position and heading take a random walk for unmodelled slip.
  const Eigen::Vector2d wheel_var(noise.wheel_m2_per_m * std::abs(u.left_m) + noise.wheel_m2,
                                  noise.wheel_m2_per_m * std::abs(u.right_m) + noise.wheel_m2);
  StateMatrix Q = model.G * wheel_var.asDiagonal() * model.G.transpose();
  const double dt = std::max(0.0, u.dt_s);
  Q(kX, kX) += noise.slip_xy_m2_per_s * dt;
  Q(kY, kY) += noise.slip_xy_m2_per_s * dt;
  Q(kTheta, kTheta) += noise.slip_theta_rad2_per_s * dt;
  Q(kV, kV) += noise.velocity_m2ps2;
  Q(kOmega, kOmega) += noise.omega_rad2ps2;
  Q(kScaleL, kScaleL) += noise.wheel_scale_var_per_s * dt;
  Q(kScaleR, kScaleR) += noise.wheel_scale_var_per_s * dt;
  // (3) P' = F P F' + Q.
  x_ = model.x;
  P_ = model.F * P_ * model.F.transpose() + Q;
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
Correction Ekf::apply(const Eigen::Matrix<double, M, 1>& nu,
                      const Eigen::Matrix<double, M, kStateSize>& H,
                      const Eigen::Matrix<double, M, M>& R, double gate_chi2) {
  Correction out;
  // (5) Innovation covariance S = H P H' + R and the chi-square gate on nu' S^-1 nu.
  const Eigen::Matrix<double, M, M> S = H * P_ * H.transpose() + R;
  const Eigen::LDLT<Eigen::Matrix<double, M, M>> ldlt(S);
  if (ldlt.info() != Eigen::Success || !nu.allFinite()) return out;
  out.mahalanobis2 = nu.dot(ldlt.solve(nu));
  out.innovation.head(M) = nu;
  if (!(out.mahalanobis2 <= gate_chi2)) return out;
  // (6) Gain K = P H' S^-1; s += K nu; Joseph form P = (I - K H) P (I - K H)' + K R K',
  //     expanded (the same for any K) to P - K HP - (K HP)' + K S K', with HP = H P: no
  //     n x n x n product (with the wheel scales n = 7: 5.35 -> 4.36 us a scan).
  const Eigen::Matrix<double, M, kStateSize> HP = H * P_;
  const Eigen::Matrix<double, kStateSize, M> K = ldlt.solve(HP).transpose();
  const StateVector x_new = x_ + K * nu;
  const StateMatrix KHP = K * HP;
  const StateMatrix P_new = P_ - KHP - KHP.transpose() + K * S * K.transpose();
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
  const SensorPoseModel model = sensorPoseModel(x_, mount);
  Eigen::Vector3d nu = sensor_pose - model.h;
  nu(2) = wrapPi(nu(2));
  return apply<3>(nu, model.H, covariance, gate_chi2);
}

StateVector Ekf::predictAhead(double dt_s) const {
  StateVector out = x_;
  const double dtheta = x_(kOmega) * dt_s;
  const double phi = x_(kTheta) + 0.5 * dtheta;
  out(kX) += x_(kV) * dt_s * std::cos(phi);
  out(kY) += x_(kV) * dt_s * std::sin(phi);
  out(kTheta) = wrapPi(x_(kTheta) + dtheta);
  return out;
}

}  // namespace nav_kalman
