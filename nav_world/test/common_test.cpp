// The helpers every package shares (common.h): each wrap's contract at its boundaries, the
// unit conversions, the sonar frame names both ways. Every package's angles go through
// these, so a boundary that slips here slips everywhere (a heading of exactly pi reported
// as -pi, a bearing of 2 pi outside the message's [0, 2 pi)).
#include "nav_world/common.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace nav_world {
namespace {

TEST(Common, WrapPiIsHalfOpenAtMinusPi) {
  EXPECT_DOUBLE_EQ(wrapPi(kPi), kPi);  // (-pi, pi]: pi stays
  EXPECT_DOUBLE_EQ(wrapPi(-kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapPi(3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapPi(-3.0 * kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapPi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapPi(kTwoPi), 0.0);
  EXPECT_NEAR(wrapPi(kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrapPi(-kPi - 0.1), kPi - 0.1, 1e-12);
  // Small angles keep their sign; the shift by pi costs absolute precision (one ulp of pi).
  EXPECT_NEAR(wrapPi(1e-12), 1e-12, 1e-15);
  EXPECT_NEAR(wrapPi(-1e-12), -1e-12, 1e-15);
  EXPECT_GT(wrapPi(1e-12), 0.0);
  EXPECT_LT(wrapPi(-1e-12), 0.0);
  EXPECT_TRUE(std::isnan(wrapPi(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(wrapPi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Common, WrapTwoPiIsHalfOpenAtTwoPi) {
  EXPECT_DOUBLE_EQ(wrapTwoPi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapTwoPi(kTwoPi), 0.0);  // [0, 2 pi): 2 pi is 0
  EXPECT_DOUBLE_EQ(wrapTwoPi(-kTwoPi), 0.0);
  EXPECT_DOUBLE_EQ(wrapTwoPi(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapTwoPi(-kPi), kPi);
  EXPECT_NEAR(wrapTwoPi(-0.1), kTwoPi - 0.1, 1e-12);
  // A tiny negative angle: 2 pi - 1e-20 rounds to 2 pi, which is outside; it must be 0.
  EXPECT_LT(wrapTwoPi(-1e-20), kTwoPi);
  EXPECT_GE(wrapTwoPi(-1e-20), 0.0);
  EXPECT_TRUE(std::isnan(wrapTwoPi(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Common, WrapsKeepTheDirectionOnRandomAngles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = any(rng);
    const double p = wrapPi(a), t = wrapTwoPi(a);
    ASSERT_GT(p, -kPi);
    ASSERT_LE(p, kPi);
    ASSERT_GE(t, 0.0);
    ASSERT_LT(t, kTwoPi);
    // The same direction: differences are whole turns.
    ASSERT_NEAR(std::remainder(p - a, kTwoPi), 0.0, 1e-9) << a;
    ASSERT_NEAR(std::remainder(t - a, kTwoPi), 0.0, 1e-9) << a;
  }
}

TEST(Common, DegreeConversionsAreInverse) {
  EXPECT_DOUBLE_EQ(180.0 * kRadPerDeg, kPi);
  EXPECT_DOUBLE_EQ(kPi * kDegPerRad, 180.0);
  EXPECT_DOUBLE_EQ(kRadPerDeg * kDegPerRad, 1.0);
}

TEST(Common, SonarFramesBothWays) {
  EXPECT_EQ(frames::sonar(0), "sonar_0_link");
  EXPECT_EQ(frames::sonar(11), "sonar_11_link");
  for (int i : {0, 5, 11, 31, 999}) EXPECT_EQ(frames::sonarIndex(frames::sonar(i)), i);
  for (const char* bad : {"sonar__link", "sonar_1", "sonar_x_link", "sonar_1234_link", "laser_link",
                          "", "sonar_-1_link", "Sonar_1_link"}) {
    EXPECT_EQ(frames::sonarIndex(bad), -1) << bad;
  }
}

}  // namespace
}  // namespace nav_world
