#include "nav_kalman/ekf.h"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <cmath>

namespace nav_kalman {
namespace {

Vector5 stateOf(double x, double y, double theta) {
  Vector5 s = Vector5::Zero();
  s << x, y, theta, 0.0, 0.0;
  return s;
}

TEST(Ekf, PredictStraightAndTurning) {
  Ekf ekf;
  ekf.reset(stateOf(1.0, 2.0, 0.0), Matrix5::Identity() * 1e-6);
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

TEST(Ekf, ReflectorJacobianMatchesFiniteDifferences) {
  // S = H P H' + R: with P = e_i e_i' the (0,0) and (1,1) entries give H(., i)^2, so the
  // model Jacobian can be checked against central differences of the predicted z.
  const Mount mount{0.12, -0.05, 0.2};
  const Eigen::Vector2d m(4.0, 3.0);
  const Vector5 s = stateOf(1.0, 0.5, 0.7);
  Ekf ekf;
  for (int i = 0; i < 3; ++i) {
    Matrix5 P = Matrix5::Zero();
    P(i, i) = 1.0;
    ekf.reset(s, P);
    Eigen::Vector2d z;
    Eigen::Matrix2d S;
    ekf.predictReflector(m, mount, 0.0, 0.0, &z, &S);
    const double h = 1e-6;
    Vector5 plus = s, minus = s;
    plus(i) += h;
    minus(i) -= h;
    Eigen::Vector2d zp, zm;
    ekf.reset(plus, P);
    ekf.predictReflector(m, mount, 0.0, 0.0, &zp, nullptr);
    ekf.reset(minus, P);
    ekf.predictReflector(m, mount, 0.0, 0.0, &zm, nullptr);
    const Eigen::Vector2d numeric((zp(0) - zm(0)) / (2 * h), wrapPi(zp(1) - zm(1)) / (2 * h));
    EXPECT_NEAR(S(0, 0), numeric(0) * numeric(0), 1e-6) << "range, state " << i;
    EXPECT_NEAR(S(1, 1), numeric(1) * numeric(1), 1e-6) << "bearing, state " << i;
    EXPECT_NEAR(S(0, 1), numeric(0) * numeric(1), 1e-6) << "cross, state " << i;
  }
}

TEST(Ekf, PredictedRangeAndBearingWithMount) {
  Ekf ekf;
  ekf.reset(stateOf(1.0, 1.0, M_PI / 2), Matrix5::Identity());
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
  Matrix5 P = Matrix5::Identity() * 0.01;
  ekf.reset(stateOf(0.05, 0.0, 0.0), P);  // truth: (0, 0, 0)
  const Correction c = ekf.correctReflector(m, 3.0, 0.0, 0.01, 0.001, mount, 13.8);
  EXPECT_TRUE(c.applied);
  EXPECT_LT(std::abs(ekf.state()(kX)), 0.01);
  EXPECT_LT(ekf.covariance()(kX, kX), 0.01);
  // A wild observation: rejected, state untouched.
  const Vector5 before = ekf.state();
  const Correction wild = ekf.correctReflector(m, 4.5, 0.0, 0.01, 0.001, mount, 13.8);
  EXPECT_FALSE(wild.applied);
  EXPECT_GT(wild.mahalanobis2, 13.8);
  EXPECT_EQ(ekf.state(), before);
  // NaN never enters the state.
  EXPECT_FALSE(ekf.correctReflector(m, std::nan(""), 0.0, 0.01, 0.001, mount, 13.8).applied);
  EXPECT_TRUE(ekf.state().allFinite());
}

TEST(Ekf, SensorPoseCorrectionAndPredictAhead) {
  Ekf ekf;
  Matrix5 P = Matrix5::Identity() * 0.01;
  Vector5 s = stateOf(1.0, 1.0, 0.0);
  s(kV) = 0.5;
  ekf.reset(s, P);
  const Mount mount{0.1, 0.0, 0.0};
  // The sensor says it is at (1.2, 1.0): the base is at (1.1, 1.0).
  const Correction c =
      ekf.correctSensorPose({1.2, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-6, mount, 16.3);
  ASSERT_TRUE(c.applied);
  EXPECT_NEAR(ekf.state()(kX), 1.1, 1e-3);
  const Vector5 ahead = ekf.predictAhead(0.02);
  EXPECT_NEAR(ahead(kX) - ekf.state()(kX), 0.5 * 0.02, 1e-9);
  EXPECT_NEAR(wrapPi(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapPi(-M_PI / 2), -M_PI / 2, 1e-12);
}

}  // namespace
}  // namespace nav_kalman
