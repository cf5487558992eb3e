// The survey's models (internal to nav_kalman's survey.cpp, ROS-free): wheel odometry
// over any interval with its Jacobian by the wheel scales and its covariance (the filter's
// motion model and noise), 2-D rotations and pose composition, and a reflector's predicted
// range and bearing with its Jacobians.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "nav_kalman/ekf.h"
#include "nav_kalman/localizer.h"
#include "nav_kalman/survey.h"

namespace nav_kalman::survey_model {

/// R(theta)^T and its derivative by theta.
Eigen::Matrix2d rotT(double th);
Eigen::Matrix2d dRotT(double th);

/// a (+) b: pose b given in the frame of pose a (x, y, yaw), in a's parent frame.
Eigen::Vector3d compose(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// Wheel odometry over any interval, from the time-ordered samples (angles interpolated).
class Odometry {
 public:
  Odometry(const std::vector<WheelSample>& wheels, const SurveyOptions& o)
      : wheels_(wheels), o_(o) {}

  double first() const { return wheels_.front().t_s; }
  double last() const { return wheels_.back().t_s; }

  struct Increment {
    Eigen::Vector3d z = Eigen::Vector3d::Zero();  ///< the pose at t1 in the frame at t0
    Eigen::Matrix<double, 3, 2> dz_dk = Eigen::Matrix<double, 3, 2>::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  };

  /// The motion from t0 to t1 with the wheel scales (kl, kr) applied.
  Increment between(double t0, double t1, double kl, double kr) const;

 private:
  void angles(double t, double* l, double* r) const;

  const std::vector<WheelSample>& wheels_;
  const SurveyOptions& o_;
};

/// Predicted (range, bearing) of `p` from the sensor at `sensor` (in base_link) with
/// base_link at `x` in map, with the Jacobians by x and by p.
struct Prediction {
  double range = 0.0, bearing = 0.0;
  Eigen::Matrix<double, 2, 3> dx;
  Eigen::Matrix2d dp;
};
Prediction predict(const Eigen::Vector3d& x, const Eigen::Vector3d& sensor,
                   const Eigen::Vector2d& p);

}  // namespace nav_kalman::survey_model
