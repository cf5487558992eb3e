#include "nav_sim/wheel_history.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nav_sim {
namespace {

/// A wheel speeding up at 1 m/s^2 from rest at wall time 10 s, sampled every 5 ms.
double ramp(double t) { return std::max(0.0, t - 10.0); }

TEST(WheelHistory, ZeroWithoutSamplesAndHeldWithOne) {
  WheelHistory h;
  EXPECT_EQ(h.at(1.0).left_mps, 0.0);
  h.add(1.0, 0.2, 0.3);
  EXPECT_EQ(h.at(0.5).left_mps, 0.2);  // before it: the only one there is
  EXPECT_EQ(h.at(1.5).right_mps, 0.3);
}

TEST(WheelHistory, ASpeedUpIsDrivenAsMeasuredNotHalfASampleLate) {
  // The robot's travel over 1 s of 2 ms steps, each at the speed at its middle: as the
  // motors drove it (0.5 m/s^2 * t^2) but for the first interval after the start of the
  // speed-up (no sample shows it yet: 8 um), where holding the newest sample at the step's
  // start lost 3.5 ms of speed-up, 1.75 mm (the simulator's error before).
  WheelHistory h;
  double next_sample = 9.9, travelled = 0.0, held = 0.0;
  for (double t = 9.9; t < 11.0 - 1e-9; t += 0.002) {
    // Samples measured by the end of the step have arrived (delivery well under 2 ms).
    while (next_sample <= t + 0.002 + 1e-9) {
      h.add(next_sample, ramp(next_sample), -ramp(next_sample));
      next_sample += 0.005;
    }
    // The old way: the newest sample measured by the step's start, over the whole step.
    const double newest_at_start = ramp(9.9 + 0.005 * std::floor((t - 9.9 + 1e-9) / 0.005));
    const WheelHistory::Speeds v = h.at(t + 0.001);
    if (t > 10.005) {
      EXPECT_NEAR(v.left_mps, ramp(t + 0.001), 1e-9) << t;
      EXPECT_NEAR(v.right_mps, -ramp(t + 0.001), 1e-9) << t;
    }
    travelled += v.left_mps * 0.002;
    held += newest_at_start * 0.002;
  }
  EXPECT_NEAR(travelled, 0.5, 1e-5);
  EXPECT_LT(held, 0.5 - 0.0015);
  EXPECT_LE(h.size(), 3u);  // samples before the one before are dropped
}

TEST(WheelHistory, ExtrapolatesAtMostOneIntervalAndHoldsAcrossAGap) {
  WheelHistory h;
  h.add(1.000, 0.10, 0.10);
  h.add(1.005, 0.11, 0.11);
  EXPECT_NEAR(h.at(1.0075).left_mps, 0.115, 1e-12);  // half an interval on
  EXPECT_NEAR(h.at(1.100).left_mps, 0.12, 1e-12);    // no further than one
  WheelHistory g;
  g.add(1.000, 0.0, 0.0);
  g.add(1.200, 0.3, 0.3);  // a stall of the emulator, or the first command after rest
  EXPECT_EQ(g.at(1.1).left_mps, 0.0);
  EXPECT_EQ(g.at(1.3).left_mps, 0.3);
}

TEST(WheelHistory, ASampleOlderThanTheNewestTakesTheNewestsTime) {
  WheelHistory h;
  h.add(2.0, 0.1, 0.1);
  h.add(1.0, 0.2, 0.2);
  EXPECT_EQ(h.newestWallS(), 2.0);
  EXPECT_EQ(h.at(2.5).left_mps, 0.2);  // two at one instant: the newer held
}

}  // namespace
}  // namespace nav_sim
