// The extended Kalman filter of the localizer (paper section III.B, made consistent; the
// derivation is in nav_kalman/README.md).
//
// State (map frame, REP 103): s = [x, y, theta, v, omega]: position (m), heading (rad,
// counter-clockwise), and the body velocity (m/s, rad/s) the paper carries as
// [dv_x, dv_y]. Prediction takes wheel odometry as the control input; corrections come
// from NAV200 reflector range/bearing and from the NAV200's own pose.
#pragma once

#include <Eigen/Core>

#include <nav_world/common.h>

namespace nav_kalman {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;
enum StateIndex { kX = 0, kY = 1, kTheta = 2, kV = 3, kOmega = 4 };

/// Mounting of the NAV200 head on base_link (nav200_link in base_link).
struct Mount {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// Wheel odometry between two instants, and the wheel velocities at the second one.
struct OdometryIncrement {
  double left_m = 0.0;  ///< rim distance of the left wheel, forward positive
  double right_m = 0.0;
  double dt_s = 0.0;
  double v_mps = 0.0;  ///< body velocity at the end of the interval
  double omega_radps = 0.0;
};

struct NoiseModel {
  double wheel_m2_per_m = 1e-6;  ///< wheel distance variance per metre travelled
  double wheel_m2 = 1e-10;       ///< and per step, for numerical health
  /// Random walk of the position and heading (unmodelled slip, a wheel radius off by a
  /// fraction of a percent). Set by the NEES test (localizer_test.cpp) on realistic
  /// odometry: the wheels' own noise covers the position; the heading needs 6e-6 rad^2/s
  /// for a 0.5 % radius error at 0.45 m/s (at 1e-6 the heading was over-confident, its
  /// error variance 1.9 times the published one).
  double slip_xy_m2_per_s = 1e-8;
  double slip_theta_rad2_per_s = 6e-6;
  double velocity_m2ps2 = 1e-4;  ///< variance of v from the wheel velocities
  double omega_rad2ps2 = 1e-3;
};

/// Result of one correction.
struct Correction {
  bool applied = false;
  double mahalanobis2 = 0.0;                             ///< nu' S^-1 nu of the innovation
  Eigen::Vector3d innovation = Eigen::Vector3d::Zero();  ///< (range m, bearing rad) or pose
};

/// The models and their Jacobians (ekf.cpp's, exposed so that tests can compare every
/// element with central differences).
struct MotionModel {
  Vector5 x = Vector5::Zero();                                          ///< s' = f(s, u)
  Matrix5 F = Matrix5::Identity();                                      ///< df/ds
  Eigen::Matrix<double, 5, 2> G = Eigen::Matrix<double, 5, 2>::Zero();  ///< df/d(dL, dR)
};
/// Motion of the midpoint between the wheels over one step: ds = (dL + dR) / 2,
/// dtheta = (dR - dL) / b, along the mid-step heading; v and omega from the input.
MotionModel motionModel(const Vector5& x, const OdometryIncrement& u, double wheel_base_m);

struct ReflectorModel {
  bool ok = false;  ///< false: the reflector is at the sensor (no direction)
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  ///< range (m), bearing (rad, wrapped)
  Eigen::Matrix<double, 2, 5> H = Eigen::Matrix<double, 2, 5>::Zero();  ///< dz/ds
};
/// A reflector at map position m seen from the NAV200 on `mount`.
ReflectorModel reflectorModel(const Vector5& x, const Eigen::Vector2d& m, const Mount& mount);

struct SensorPoseModel {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  ///< nav200_link in map (heading unwrapped)
  Eigen::Matrix<double, 3, 5> H = Eigen::Matrix<double, 3, 5>::Zero();  ///< dh/ds
};
SensorPoseModel sensorPoseModel(const Vector5& x, const Mount& mount);

class Ekf {
 public:
  Ekf() { reset(Vector5::Zero(), Matrix5::Identity()); }
  void reset(const Vector5& state, const Matrix5& covariance);

  const Vector5& state() const { return x_; }
  const Matrix5& covariance() const { return P_; }

  /// (1) Predict with wheel odometry: s' = f(s, u), P' = F P F' + G U G' + Q.
  void predict(const OdometryIncrement& u, double wheel_base_m, const NoiseModel& noise);

  /// (2) Correct with a reflector at map position `reflector` seen at range (m) and
  /// bearing (rad, counter-clockwise in nav200_link). Rejected (not applied) when the
  /// innovation's Mahalanobis distance exceeds gate_chi2.
  Correction correctReflector(const Eigen::Vector2d& reflector, double range_m, double bearing_rad,
                              double range_sigma_m, double bearing_sigma_rad, const Mount& mount,
                              double gate_chi2);

  /// Predicted range/bearing of a reflector and their 2x2 innovation covariance (for
  /// data association); range_sigma_m is the measurement noise to add.
  void predictReflector(const Eigen::Vector2d& reflector, const Mount& mount, double range_sigma_m,
                        double bearing_sigma_rad, Eigen::Vector2d* z, Eigen::Matrix2d* S) const;

  /// (3) Correct with the NAV200's own pose (x, y, heading of nav200_link in map) and its
  /// covariance.
  Correction correctSensorPose(const Eigen::Vector3d& sensor_pose,
                               const Eigen::Matrix3d& covariance, const Mount& mount,
                               double gate_chi2);

  /// The one-step prediction s(k+1|k) dt_s ahead at the current velocity (the paper's
  /// estimate of the next step, used for steering). Covariance not propagated.
  Vector5 predictAhead(double dt_s) const;

 private:
  template <int M>
  Correction apply(const Eigen::Matrix<double, M, 1>& nu, const Eigen::Matrix<double, M, 5>& H,
                   const Eigen::Matrix<double, M, M>& R, double gate_chi2);

  Vector5 x_;
  Matrix5 P_;
};

/// (-pi, pi] (nav_world/common.h).
using nav_world::wrapPi;

}  // namespace nav_kalman
