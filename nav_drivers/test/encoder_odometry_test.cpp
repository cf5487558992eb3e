#include "nav_drivers/encoder_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "paper_robot.h"

namespace nav_drivers {
namespace {

OdometryOptions options(int bits = 32) {
  OdometryOptions o = testing::paperOdometry();
  o.counter_bits = bits;
  return o;
}

TEST(EncoderOdometry, TickDeltaUnwrapsAtTheCounterWidth) {
  EncoderOdometry odo16(options(16));
  EXPECT_EQ(odo16.tickDelta(65530, 4), 10);       // forward across the wrap
  EXPECT_EQ(odo16.tickDelta(4, 65530), -10);      // backward across it
  EXPECT_EQ(odo16.tickDelta(100, 32867), 32767);  // just under half the range: forward
  EXPECT_EQ(odo16.tickDelta(100, 32868), -32768);
  EncoderOdometry odo32(options(32));
  EXPECT_EQ(odo32.tickDelta(INT32_MAX - 2, INT32_MIN + 3), 6);
  EXPECT_EQ(odo32.tickDelta(INT32_MIN + 3, INT32_MAX - 2), -6);
}

TEST(EncoderOdometry, FirstSampleIsTheReference) {
  EncoderOdometry odo(options());
  EXPECT_FALSE(odo.update(1.0, 5000, -7000).has_value());
  EXPECT_TRUE(odo.initialized());
  EXPECT_EQ(odo.state().x_m, 0.0);
  EXPECT_EQ(odo.state().left_rad, 0.0);
}

TEST(EncoderOdometry, StraightLineThroughA16BitWrap) {
  const OdometryOptions o = options(16);
  EncoderOdometry odo(o);
  // 1 m forward in 100 samples of 0.01 s: ticks per metre = 2048 / (2 pi 0.075).
  const double ticks_per_m = o.encoder_ticks_per_rev / (2.0 * M_PI * o.wheel_radius_m);
  const int32_t start = 65000;
  odo.update(0.0, start, start);
  for (int i = 1; i <= 100; ++i) {
    const auto t = static_cast<int64_t>(std::llround(start + ticks_per_m * 0.01 * i));
    const auto wrapped = static_cast<int32_t>(t & 0xffff);
    ASSERT_FALSE(odo.update(0.01 * i, wrapped, wrapped).has_value()) << i;
  }
  EXPECT_NEAR(odo.state().x_m, 1.0, 1e-3);
  EXPECT_NEAR(odo.state().y_m, 0.0, 1e-12);
  EXPECT_NEAR(odo.state().v_mps, 1.0, 0.02);
}

TEST(EncoderOdometry, ExactArcClosesACircleWithCoarseSamples) {
  // Wheels at constant speeds drive a circle; integrating it as exact arcs in only 8
  // samples per turn lands back on the start (a midpoint rule would not be exact).
  OdometryOptions o = options();
  o.encoder_ticks_per_rev = 1 << 20;  // fine ticks: the test is about the integration
  o.max_plausible_speed_mps = 100.0;
  EncoderOdometry odo(o);
  const double b = o.wheel_base_m, r = o.wheel_radius_m, radius = 1.0;
  const double turn = 2.0 * M_PI;  // one revolution of the base
  const double left_m = (radius - b / 2) * turn, right_m = (radius + b / 2) * turn;
  const double per_rad = o.encoder_ticks_per_rev / (2.0 * M_PI);
  odo.update(0.0, 0, 0);
  for (int k = 1; k <= 8; ++k) {
    const double f = k / 8.0;
    odo.update(f, static_cast<int32_t>(std::llround(left_m * f / r * per_rad)),
               static_cast<int32_t>(std::llround(right_m * f / r * per_rad)));
    if (k == 4) {  // half a turn: the far side of the circle
      EXPECT_NEAR(odo.state().x_m, 0.0, 1e-4);
      EXPECT_NEAR(odo.state().y_m, 2.0 * radius, 1e-4);
    }
  }
  EXPECT_NEAR(odo.state().x_m, 0.0, 1e-4);
  EXPECT_NEAR(odo.state().y_m, 0.0, 1e-4);
  EXPECT_NEAR(odo.state().yaw_rad, 0.0, 1e-5);
}

TEST(EncoderOdometry, ImplausibleJumpIsDroppedAndReReferenced) {
  const OdometryOptions o = options();
  EncoderOdometry odo(o);
  odo.update(0.0, 0, 0);
  odo.update(0.01, 20, 20);
  const double x = odo.state().x_m;
  // 1e6 ticks in 10 ms: hundreds of m/s.
  EXPECT_EQ(odo.update(0.02, 1000000, 20), OdometryReject::kImplausible);
  EXPECT_EQ(odo.state().x_m, x);
  // The jumped counters are the new reference: the next small step integrates normally.
  EXPECT_FALSE(odo.update(0.03, 1000010, 30).has_value());
  EXPECT_GT(odo.state().x_m, x);
  EXPECT_LT(odo.state().x_m - x, 0.01);
}

TEST(EncoderOdometry, TimeMustIncrease) {
  EncoderOdometry odo(options());
  odo.update(1.0, 0, 0);
  EXPECT_EQ(odo.update(1.0, 5, 5), OdometryReject::kNotMonotonic);
  EXPECT_EQ(odo.update(0.5, 5, 5), OdometryReject::kNotMonotonic);
  EXPECT_FALSE(odo.update(1.01, 5, 5).has_value());
}

TEST(EncoderOdometry, BadOptionsThrowNamingTheField) {
  OdometryOptions o = options();
  o.counter_bits = 8;
  EXPECT_THROW(EncoderOdometry{o}, std::invalid_argument);
  EXPECT_THROW(EncoderOdometry{OdometryOptions{}}, std::invalid_argument);  // no geometry
  o = options();
  o.wheel_radius_m = 0.0;
  try {
    EncoderOdometry odo(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wheel_radius_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace nav_drivers
