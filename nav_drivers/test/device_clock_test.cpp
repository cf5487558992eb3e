#include "nav_drivers/device_clock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

namespace nav_drivers {
namespace {

/// The PC clock when the device booted, and the device's drift: it runs 100 ppm slow.
constexpr double kPcAtBoot = 1.8e9 + 12.5;
constexpr double kDrift = 100e-6;

/// The PC time at which the device's clock read `device_t`.
double pcOf(double device_t) { return kPcAtBoot + device_t * (1.0 + kDrift); }

struct Packet {
  double device_t, arrival;
};

/// 100 Hz packets for `seconds` of device time: a 0.3 ms link plus exponential jitter
/// (mean 2 ms), every 5 s the packets of 0.3 s held back and delivered at once, and from
/// 60 s an outage of 1.5 s (all of a bin held back).
std::vector<Packet> jitteredStream(double seconds, unsigned seed) {
  std::mt19937 rng(seed);
  std::exponential_distribution<double> jitter(1.0 / 0.002);
  std::vector<Packet> out;
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) {
    const double d = 0.01 * k;
    double arrival = pcOf(d) + 0.0003 + jitter(rng);
    const double in_period = std::fmod(d, 5.0);
    if (in_period >= 2.0 && in_period < 2.3) arrival = std::max(arrival, pcOf(d - in_period + 2.3));
    if (d >= 60.0 && d < 61.5) arrival = std::max(arrival, pcOf(61.5));
    out.push_back({d, arrival});
  }
  // Delivered in arrival order (a burst may reorder nothing: the link is FIFO).
  for (size_t i = 1; i < out.size(); ++i)
    out[i].arrival = std::max(out[i].arrival, out[i - 1].arrival);
  return out;
}

TEST(DeviceClock, StampsAClockFromItsOwnBootInPcTimeThroughJitterAndBursts) {
  DeviceClock clock;
  double worst = 0.0;
  long late = 0;
  for (const Packet& p : jitteredStream(120.0, 1)) {
    const DeviceClock::Stamp s = clock.observe(p.arrival, p.device_t);
    late += s.late ? 1 : 0;
    if (p.device_t > 2.0) worst = std::max(worst, std::abs(s.pc_t_s - pcOf(p.device_t)));
  }
  std::cout << "worst stamp error " << worst * 1e3 << " ms, drift " << clock.driftPpm() << " ppm"
            << std::endl;
  // The bursts' 0.3 s are within late_s = 0.5 s; of the outage, the first second's
  // packets are late (delivered 0.5 to 1.5 s after their stamps).
  EXPECT_NEAR(static_cast<double>(late), 100.0, 1.0);
  EXPECT_EQ(clock.resets(), 0);
  // The link's least delay (0.3 ms) is in every stamp; the rest is the minima's jitter.
  EXPECT_LE(worst, 0.0015);
  EXPECT_NEAR(clock.driftPpm(), 100.0, 20.0);
}

TEST(DeviceClock, APacketHeldBackLongerThanLateIsLate) {
  DeviceClock clock;
  for (int k = 0; k < 500; ++k) EXPECT_FALSE(clock.observe(pcOf(0.01 * k), 0.01 * k).late);
  const DeviceClock::Stamp held = clock.observe(pcOf(5.0) + 0.8, 5.0);
  EXPECT_TRUE(held.late);
  EXPECT_NEAR(held.delay_s, 0.8, 1e-3);                // the drift (0.5 ms in 5 s) not yet fitted
  EXPECT_FALSE(clock.observe(pcOf(5.01), 5.01).late);  // the next one is on time
  EXPECT_EQ(clock.lateCount(), 1);
  EXPECT_EQ(clock.resets(), 0);
}

TEST(DeviceClock, ARebootIsLearnedAgain) {
  DeviceClock clock;
  for (int k = 0; k < 1000; ++k) clock.observe(pcOf(0.01 * k), 0.01 * k);
  // Rebooted at PC time pcOf(10) + 2: its clock from 0 again.
  const double boot = pcOf(10.0) + 2.0;
  for (int k = 0; k < 300; ++k) {
    const double d = 0.01 * k;
    const DeviceClock::Stamp s = clock.observe(boot + d + 0.0005, d);
    EXPECT_FALSE(s.late) << k;
    EXPECT_NEAR(s.pc_t_s, boot + d, 0.001) << k;
  }
  EXPECT_EQ(clock.resets(), 1);
}

TEST(DeviceClock, APcClockStepIsLearnedAgainAfterResetAfter) {
  DeviceClockOptions o;
  o.reset_after_s = 3.0;
  DeviceClock clock(o);
  for (int k = 0; k < 1000; ++k) clock.observe(pcOf(0.01 * k), 0.01 * k);
  // The PC clock set forward by 10 s: every packet looks 10 s late, for 3 s; then the
  // relation is learned again and they are on time.
  long late = 0;
  for (int k = 1000; k < 1600; ++k) {
    const double d = 0.01 * k;
    late += clock.observe(pcOf(d) + 10.0, d).late ? 1 : 0;
  }
  EXPECT_EQ(clock.resets(), 1);
  EXPECT_NEAR(static_cast<double>(late), 300.0, 2.0);
  EXPECT_FALSE(clock.observe(pcOf(16.0) + 10.0, 16.0).late);
}

TEST(DeviceClock, AReplayedLogAtFourTimesIsNeverLate) {
  DeviceClockOptions o;
  o.late_s = 0.0;
  DeviceClock clock(o);
  for (int k = 0; k < 3000; ++k) {
    const double d = 100.0 + 0.01 * k;
    EXPECT_FALSE(clock.observe(5000.0 + 0.01 * k / 4.0, d).late);
  }
  EXPECT_EQ(clock.resets(), 0);
  EXPECT_NEAR(clock.toPc(130.0), 5000.0 + 30.0 / 4.0, 1e-3);  // the drift fit takes x 1/4
}

TEST(DeviceClock, OptionsAreChecked) {
  DeviceClockOptions o;
  o.bin_s = 0.0;
  EXPECT_THROW(DeviceClock{o}, std::invalid_argument);
  o = DeviceClockOptions{};
  o.window_bins = 1;
  EXPECT_THROW(DeviceClock{o}, std::invalid_argument);
  o = DeviceClockOptions{};
  o.late_s = -1.0;
  EXPECT_THROW(DeviceClock{o}, std::invalid_argument);
}

}  // namespace
}  // namespace nav_drivers
