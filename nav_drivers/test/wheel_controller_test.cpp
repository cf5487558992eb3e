#include "nav_drivers/wheel_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "paper_robot.h"

namespace nav_drivers {
namespace {

TEST(WheelController, FeedForwardInvertsTheMotorsSteadyState) {
  WheelControlOptions o = testing::paperControl();
  WheelController c(o);
  EXPECT_EQ(c.feedForward(0.0), 0.0);
  // speed = full * (duty - dead_band) / (1 - dead_band)  <=>  duty = ff(speed)
  for (double v : {0.01, 0.1, 0.3, 0.6, -0.2}) {
    const double d = c.feedForward(v);
    EXPECT_NEAR(
        std::copysign(o.speed_at_full_duty_mps * (std::abs(d) - o.dead_band) / (1.0 - o.dead_band),
                      d),
        v, 1e-12);
  }
}

TEST(WheelController, RampsAtTheAccelerationLimit) {
  WheelControlOptions o = testing::paperControl();
  o.max_accel_mps2 = 1.0;
  WheelController c(o);
  c.step(0.5, 0.0, 0.1);
  EXPECT_NEAR(c.rampedTarget(), 0.1, 1e-12);
  c.step(0.5, 0.0, 0.1);
  EXPECT_NEAR(c.rampedTarget(), 0.2, 1e-12);
  c.step(-0.5, 0.0, 1.0);
  EXPECT_NEAR(c.rampedTarget(), -0.5, 1e-12);  // clamped to max speed, then reached
}

TEST(WheelController, DutyIsClampedAndTheIntegralDoesNotWindUp) {
  WheelControlOptions o = testing::paperControl();
  o.max_duty = 0.5;
  o.max_accel_mps2 = 100.0;
  WheelController c(o);
  // Stalled wheel: the error stays, the duty saturates at max_duty...
  for (int i = 0; i < 500; ++i) EXPECT_LE(std::abs(c.step(0.5, 0.0, 0.01)), 0.5);
  // ...and once the wheel catches up, the duty falls back at once (no wound-up integral).
  const double d = c.step(0.5, 0.5, 0.01);
  EXPECT_LT(d, c.feedForward(0.5) + o.integral_limit + 1e-9);
}

TEST(WheelController, RestWithZeroTargetGivesZeroDuty) {
  WheelController c(testing::paperControl());
  EXPECT_EQ(c.step(0.0, 0.0, 0.02), 0.0);
  c.step(0.3, 0.0, 0.02);
  c.reset();
  EXPECT_EQ(c.rampedTarget(), 0.0);
  EXPECT_EQ(c.step(0.0, 0.0, 0.02), 0.0);
}

TEST(WheelController, BadOptionsThrow) {
  WheelControlOptions o = testing::paperControl();
  o.dead_band = 1.0;
  EXPECT_THROW(WheelController{o}, std::invalid_argument);
  o = testing::paperControl();
  o.max_duty = 1.5;
  EXPECT_THROW(WheelController{o}, std::invalid_argument);
}

}  // namespace
}  // namespace nav_drivers
