#include "nav_kalman/ekf.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

namespace nav_kalman {
namespace {

StateVector stateOf(double x, double y, double theta) {
  StateVector s = StateVector::Zero();
  s << x, y, theta, 0.0, 0.0, 0.0, 0.0;
  return s;
}

TEST(Ekf, PredictStraightAndTurning) {
  Ekf ekf;
  ekf.reset(stateOf(1.0, 2.0, 0.0), StateMatrix::Identity() * 1e-6);
  NoiseModel noise;
  ekf.predict({0.1, 0.1, 0.2, 0.5, 0.0}, 0.4, noise);
  EXPECT_NEAR(ekf.state()(kX), 1.1, 1e-12);
  EXPECT_NEAR(ekf.state()(kY), 2.0, 1e-12);
  EXPECT_NEAR(ekf.state()(kV), 0.5, 1e-12);
  EXPECT_GT(ekf.covariance()(kX, kX), 1e-6);  // uncertainty grows
  // Turning on the spot: dtheta = (dR - dL) / b = 0.2 / 0.4.
  ekf.predict({-0.1, 0.1, 0.2, 0.0, 1.0}, 0.4, noise);
  EXPECT_NEAR(ekf.state()(kTheta), 0.5, 1e-12);
  EXPECT_NEAR(ekf.state()(kX), 1.1, 1e-12);
  // Heading uncertainty couples into the position on the next straight step.
  ekf.predict({0.5, 0.5, 1.0, 0.5, 0.0}, 0.4, noise);
  EXPECT_GT(std::abs(ekf.covariance()(kY, kTheta)), 0.0);
}

// Every Jacobian element against central differences of its own model, at random states,
// mounts and steps: a flipped sign, a swapped column or a missing term in any element
// fails (the angle outputs are differenced through wrapPi).
constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;

template <int M, typename Model>
Eigen::Matrix<double, M, kStateSize> numericJacobian(const StateVector& x, const Model& model,
                                                     const std::vector<int>& angle_rows) {
  Eigen::Matrix<double, M, kStateSize> J;
  for (int i = 0; i < kStateSize; ++i) {
    StateVector plus = x, minus = x;
    plus(i) += kStep;
    minus(i) -= kStep;
    Eigen::Matrix<double, M, 1> d = model(plus) - model(minus);
    for (int row : angle_rows) d(row) = wrapPi(d(row));
    J.col(i) = d / (2.0 * kStep);
  }
  return J;
}

struct RandomCase {
  StateVector x;
  Mount mount;
  Eigen::Vector2d reflector;
  OdometryIncrement u;
};

RandomCase randomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-5.0, 5.0), angle(-3.1, 3.1), speed(-0.5, 0.5),
      offset(-0.3, 0.3), wheel(-0.02, 0.02), scale(-0.02, 0.02);
  RandomCase c;
  c.x << pos(rng), pos(rng), angle(rng), speed(rng), speed(rng), scale(rng), scale(rng);
  c.mount = {offset(rng), offset(rng), angle(rng)};
  do {
    c.reflector = Eigen::Vector2d(pos(rng), pos(rng));
  } while ((c.reflector - c.x.head<2>()).norm() < 1.0);
  c.u = {wheel(rng), wheel(rng), 0.01, speed(rng), speed(rng)};
  return c;
}

TEST(Ekf, MotionJacobiansMatchCentralDifferences) {
  std::mt19937 rng(7);
  const double b = 0.4;
  for (int n = 0; n < 200; ++n) {
    const RandomCase c = randomCase(rng);
    const MotionModel m = motionModel(c.x, c.u, b);
    const auto f = [&](const StateVector& x) { return motionModel(x, c.u, b).x; };
    const StateMatrix F = numericJacobian<kStateSize>(c.x, f, {kTheta});
    // G: the derivative with respect to the wheel distances (dL, dR).
    Eigen::Matrix<double, kStateSize, 2> G;
    for (int j = 0; j < 2; ++j) {
      OdometryIncrement plus = c.u, minus = c.u;
      (j == 0 ? plus.left_m : plus.right_m) += kStep;
      (j == 0 ? minus.left_m : minus.right_m) -= kStep;
      StateVector d = motionModel(c.x, plus, b).x - motionModel(c.x, minus, b).x;
      d(kTheta) = wrapPi(d(kTheta));
      G.col(j) = d / (2.0 * kStep);
    }
    for (int r = 0; r < kStateSize; ++r) {
      for (int col = 0; col < kStateSize; ++col)
        ASSERT_NEAR(m.F(r, col), F(r, col), kTolerance)
            << "F(" << r << ", " << col << "), case " << n;
      for (int col = 0; col < 2; ++col)
        ASSERT_NEAR(m.G(r, col), G(r, col), kTolerance)
            << "G(" << r << ", " << col << "), case " << n;
    }
  }
}

TEST(Ekf, ReflectorJacobianMatchesCentralDifferences) {
  std::mt19937 rng(11);
  for (int n = 0; n < 200; ++n) {
    const RandomCase c = randomCase(rng);
    const ReflectorModel m = reflectorModel(c.x, c.reflector, c.mount);
    ASSERT_TRUE(m.ok);
    const auto h = [&](const StateVector& x) { return reflectorModel(x, c.reflector, c.mount).z; };
    const Eigen::Matrix<double, 2, kStateSize> H = numericJacobian<2>(c.x, h, {1});
    for (int r = 0; r < 2; ++r)
      for (int col = 0; col < kStateSize; ++col)
        ASSERT_NEAR(m.H(r, col), H(r, col), kTolerance)
            << "H(" << r << ", " << col << "), case " << n;
  }
  // The reflector at the sensor has no direction: no model, and the filter never uses it.
  EXPECT_FALSE(
      reflectorModel(StateVector::Zero(), Eigen::Vector2d(0.1, 0.0), Mount{0.1, 0.0, 0.0}).ok);
}

TEST(Ekf, SensorPoseJacobianMatchesCentralDifferences) {
  std::mt19937 rng(13);
  for (int n = 0; n < 200; ++n) {
    const RandomCase c = randomCase(rng);
    const SensorPoseModel m = sensorPoseModel(c.x, c.mount);
    const auto h = [&](const StateVector& x) { return sensorPoseModel(x, c.mount).h; };
    const Eigen::Matrix<double, 3, kStateSize> H = numericJacobian<3>(c.x, h, {2});
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < kStateSize; ++col)
        ASSERT_NEAR(m.H(r, col), H(r, col), kTolerance)
            << "H(" << r << ", " << col << "), case " << n;
  }
}

TEST(Ekf, FilterUsesItsModels) {
  // What predict and predictReflector compute is what the models say (so that the checks
  // above are checks of the filter): the state, and S = H P H' + R element by element.
  std::mt19937 rng(17);
  const RandomCase c = randomCase(rng);
  StateMatrix P = StateMatrix::Identity() * 0.01;
  P(kX, kTheta) = P(kTheta, kX) = 0.002;
  Ekf ekf;
  ekf.reset(c.x, P);
  Eigen::Vector2d z;
  Eigen::Matrix2d S;
  ekf.predictReflector(c.reflector, c.mount, 0.03, 0.002, &z, &S);
  const ReflectorModel m = reflectorModel(c.x, c.reflector, c.mount);
  Eigen::Matrix2d expected = m.H * P * m.H.transpose();
  expected(0, 0) += 0.03 * 0.03;
  expected(1, 1) += 0.002 * 0.002;
  EXPECT_TRUE(z.isApprox(m.z, 1e-12));
  EXPECT_TRUE(S.isApprox(expected, 1e-12)) << S << "\n" << expected;
  ekf.predict(c.u, 0.4, NoiseModel{});
  const StateVector next = motionModel(c.x, c.u, 0.4).x;
  EXPECT_TRUE(ekf.state().isApprox(next, 1e-12)) << ekf.state().transpose();
}

TEST(Ekf, PredictedRangeAndBearingWithMount) {
  Ekf ekf;
  ekf.reset(stateOf(1.0, 1.0, M_PI / 2), StateMatrix::Identity());
  // Mount 0.1 m forward: the sensor is at (1.0, 1.1), facing +y.
  Eigen::Vector2d z;
  ekf.predictReflector({1.0, 3.1}, Mount{0.1, 0.0, 0.0}, 0.0, 0.0, &z, nullptr);
  EXPECT_NEAR(z(0), 2.0, 1e-12);
  EXPECT_NEAR(z(1), 0.0, 1e-12);  // straight ahead
  ekf.predictReflector({0.0, 1.1}, Mount{0.1, 0.0, 0.0}, 0.0, 0.0, &z, nullptr);
  EXPECT_NEAR(z(1), M_PI / 2, 1e-12);  // to the left: +90 deg (counter-clockwise)
}

TEST(Ekf, CorrectionPullsTowardsTheTruthAndTheGateRejects) {
  const Mount mount;
  const Eigen::Vector2d m(3.0, 0.0);
  Ekf ekf;
  StateMatrix P = StateMatrix::Identity() * 0.01;
  ekf.reset(stateOf(0.05, 0.0, 0.0), P);  // truth: (0, 0, 0)
  const Correction c = ekf.correctReflector(m, 3.0, 0.0, 0.01, 0.001, mount, 13.8);
  EXPECT_TRUE(c.applied);
  EXPECT_LT(std::abs(ekf.state()(kX)), 0.01);
  EXPECT_LT(ekf.covariance()(kX, kX), 0.01);
  // A wild observation: rejected, state untouched.
  const StateVector before = ekf.state();
  const Correction wild = ekf.correctReflector(m, 4.5, 0.0, 0.01, 0.001, mount, 13.8);
  EXPECT_FALSE(wild.applied);
  EXPECT_GT(wild.mahalanobis2, 13.8);
  EXPECT_EQ(ekf.state(), before);
  // NaN never enters the state.
  EXPECT_FALSE(ekf.correctReflector(m, std::nan(""), 0.0, 0.01, 0.001, mount, 13.8).applied);
  EXPECT_TRUE(ekf.state().allFinite());
}

TEST(Ekf, BearingInnovationIsWrappedAcrossZero) {
  // The reflector straight ahead, the estimate at -0.2 deg: the model predicts +0.2 deg;
  // the NAV200 reports bearings in [0, 2 pi) and measures 359.95 deg (-0.05 deg: the truth
  // at +0.05 deg). The innovation is -0.25 deg, not +359.75 deg: the correction is small,
  // applied, and turns the estimate towards the truth.
  const Mount mount;
  const Eigen::Vector2d m(3.0, 0.0);
  Ekf ekf;
  const double heading = -0.2 * M_PI / 180.0;
  ekf.reset(stateOf(0.0, 0.0, heading), StateMatrix::Identity() * 1e-4);
  Eigen::Vector2d z;
  ekf.predictReflector(m, mount, 0.0, 0.0, &z, nullptr);
  ASSERT_NEAR(z(1), 0.2 * M_PI / 180.0, 1e-12);
  const Correction c =
      ekf.correctReflector(m, 3.0, 2.0 * M_PI - 0.05 * M_PI / 180.0, 0.01, 0.001, mount, 13.8);
  ASSERT_TRUE(c.applied) << "mahalanobis2 " << c.mahalanobis2;
  EXPECT_NEAR(c.innovation(1), -0.25 * M_PI / 180.0, 1e-9);
  EXPECT_GT(ekf.state()(kTheta), heading);
  EXPECT_LT(ekf.state()(kTheta), 0.05 * M_PI / 180.0);
}

TEST(Ekf, SensorPoseCorrectionAndPredictAhead) {
  Ekf ekf;
  StateMatrix P = StateMatrix::Identity() * 0.01;
  StateVector s = stateOf(1.0, 1.0, 0.0);
  s(kV) = 0.5;
  ekf.reset(s, P);
  const Mount mount{0.1, 0.0, 0.0};
  // The sensor says it is at (1.2, 1.0): the base is at (1.1, 1.0).
  const Correction c =
      ekf.correctSensorPose({1.2, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-6, mount, 16.3);
  ASSERT_TRUE(c.applied);
  EXPECT_NEAR(ekf.state()(kX), 1.1, 1e-3);
  const StateVector ahead = ekf.predictAhead(0.02);
  EXPECT_NEAR(ahead(kX) - ekf.state()(kX), 0.5 * 0.02, 1e-9);
  EXPECT_NEAR(wrapPi(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapPi(-M_PI / 2), -M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace nav_kalman
