#include "nav_drivers/latency_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace nav_drivers {
namespace {

TEST(LatencyStats, NearestRankPercentiles) {
  LatencyStats s;
  EXPECT_EQ(s.percentile(0.5), 0.0);
  for (int i = 1; i <= 100; ++i) s.add(i * 1e-3);
  EXPECT_DOUBLE_EQ(s.percentile(0.5), 50e-3);
  EXPECT_DOUBLE_EQ(s.percentile(0.99), 99e-3);
  EXPECT_DOUBLE_EQ(s.percentile(1.0), 100e-3);
  EXPECT_DOUBLE_EQ(s.percentile(0.0), 1e-3);
}

TEST(LatencyStats, RingKeepsTheRecentSamplesAndIgnoresBadOnes) {
  LatencyStats s(10);
  for (int i = 0; i < 10; ++i) s.add(1.0);
  for (int i = 0; i < 10; ++i) s.add(2.0);
  s.add(std::nan(""));
  s.add(-1.0);
  EXPECT_EQ(s.count(), 10U);
  EXPECT_EQ(s.total(), 20);
  EXPECT_DOUBLE_EQ(s.percentile(0.0), 2.0);
}

}  // namespace
}  // namespace nav_drivers
