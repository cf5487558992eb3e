// The extended Kalman filter of the localizer (paper section III.B, made consistent; the
// derivation is in nav_kalman/README.md).
//
// State (map frame, REP 103): s = [x, y, theta, v, omega, k_L, k_R]: position (m), heading
// (rad, counter-clockwise), the body velocity (m/s, rad/s) the paper carries as
// [dv_x, dv_y], and each wheel's scale error (the ground moves (1 + k) times the distance
// odometry reports: a radius off by a fraction of a percent, worn or loaded tyres), which
// the corrections learn while the robot moves. Prediction takes wheel odometry as the
// control input; corrections come from NAV200 reflector range/bearing and from the NAV200's
// own pose.
#pragma once

#include <Eigen/Core>

#include <nav_world/common.h>

namespace nav_kalman {

constexpr int kStateSize = 7;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
enum StateIndex { kX = 0, kY = 1, kTheta = 2, kV = 3, kOmega = 4, kScaleL = 5, kScaleR = 6 };

/// Mounting of the NAV200 head on base_link (nav200_link in base_link).
struct Mount {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// base_link's pose (x, y, theta) in map from nav200_link's (x, y, psi) there:
/// theta = psi - mount yaw, p = p_s - R(theta) t.
Eigen::Vector3d basePoseFromSensor(const Eigen::Vector3d& sensor, const Mount& mount);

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
  /// Random walk of the position and heading (unmodelled slip). Set by the NEES test
  /// (localizer_test.cpp) on realistic odometry: with the wheel scales in the state the
  /// heading needs 1e-6 rad^2/s (heading NEES 1.01; before the scales, 6e-6 covered a
  /// 0.5 % radius error, and with the scales it made the heading twice too cautious).
  double slip_xy_m2_per_s = 1e-8;
  double slip_theta_rad2_per_s = 1e-6;
  /// The wheel scale errors: their variance at a (re)start (1 %: a radius within a
  /// percent of the nominal), and their random walk (tyres change slowly).
  double wheel_scale_initial_var = 1e-4;
  double wheel_scale_var_per_s = 1e-10;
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
  StateVector x = StateVector::Zero();      ///< s' = f(s, u)
  StateMatrix F = StateMatrix::Identity();  ///< df/ds
  Eigen::Matrix<double, kStateSize, 2> G =
      Eigen::Matrix<double, kStateSize, 2>::Zero();  ///< df/d(dL, dR)
};
/// Motion of the midpoint between the wheels over one step with the wheels' true distances
/// dL' = (1 + k_L) dL, dR' = (1 + k_R) dR: ds = (dL' + dR') / 2, dtheta = (dR' - dL') / b,
/// along the mid-step heading; v and omega from the input; k_L, k_R unchanged.
MotionModel motionModel(const StateVector& x, const OdometryIncrement& u, double wheel_base_m);

struct ReflectorModel {
  bool ok = false;  ///< false: the reflector is at the sensor (no direction)
  Eigen::Vector2d z = Eigen::Vector2d::Zero();  ///< range (m), bearing (rad, wrapped)
  Eigen::Matrix<double, 2, kStateSize> H = Eigen::Matrix<double, 2, kStateSize>::Zero();  ///< dz/ds
};
/// A reflector at map position m seen from the NAV200 on `mount`.
ReflectorModel reflectorModel(const StateVector& x, const Eigen::Vector2d& m, const Mount& mount);

struct SensorPoseModel {
  Eigen::Vector3d h = Eigen::Vector3d::Zero();  ///< nav200_link in map (heading unwrapped)
  Eigen::Matrix<double, 3, kStateSize> H = Eigen::Matrix<double, 3, kStateSize>::Zero();  ///< dh/ds
};
SensorPoseModel sensorPoseModel(const StateVector& x, const Mount& mount);

class Ekf {
 public:
  Ekf() { reset(StateVector::Zero(), StateMatrix::Identity()); }
  void reset(const StateVector& state, const StateMatrix& covariance);

  const StateVector& state() const { return x_; }
  const StateMatrix& covariance() const { return P_; }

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
  StateVector predictAhead(double dt_s) const;

 private:
  template <int M>
  Correction apply(const Eigen::Matrix<double, M, 1>& nu,
                   const Eigen::Matrix<double, M, kStateSize>& H,
                   const Eigen::Matrix<double, M, M>& R, double gate_chi2);

  StateVector x_;
  StateMatrix P_;
};

/// (-pi, pi] (nav_world/common.h).
using nav_world::wrapPi;

}  // namespace nav_kalman
