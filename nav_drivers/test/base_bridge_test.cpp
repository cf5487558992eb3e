#include "nav_drivers/base_bridge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "paper_robot.h"

namespace nav_drivers {
namespace {

class BaseBridgeTest : public ::testing::Test {
 protected:
  BaseBridgeTest() : bridge_(options()) {}
  static BridgeOptions options() {
    BridgeOptions o;
    o.odometry = testing::paperOdometry();
    o.control = testing::paperControl();
    o.sonar_count = 3;
    return o;
  }
  /// An encoder packet with the device clock equal to the PC clock t.
  PacketResult encoders(double t, int32_t seq, int32_t left, int32_t right) {
    const auto p = encode(toLcm(EncoderSample{t, seq, left, right}));
    return bridge_.onEncoderPacket(t, p.data(), p.size());
  }
  long count(const std::string& tag) const {
    const auto it = bridge_.drops().find(tag);
    return it == bridge_.drops().end() ? 0 : it->second;
  }
  BaseBridge bridge_;
};

TEST_F(BaseBridgeTest, BrakesUntilItHasCommandAndEncoders) {
  EXPECT_FALSE(bridge_.control(100.0, 0.02).enable);  // nothing yet
  bridge_.setWheelSpeeds(100.0, 0.2, 0.2);
  EXPECT_FALSE(bridge_.control(100.0, 0.02).enable);  // no encoders yet
  ASSERT_TRUE(encoders(100.0, 0, 0, 0).accepted);
  const MotorCommand c = bridge_.control(100.01, 0.02);
  EXPECT_TRUE(c.enable);
  EXPECT_GT(c.duty_left, 0.0);
  EXPECT_GT(c.duty_right, 0.0);
}

TEST_F(BaseBridgeTest, CommandTimeoutBrakes) {
  encoders(100.0, 0, 0, 0);
  bridge_.setWheelSpeeds(100.0, 0.3, 0.3);
  encoders(100.2, 1, 0, 0);
  EXPECT_TRUE(bridge_.control(100.2, 0.02).enable);  // 0.2 s old: within 0.25 s
  encoders(100.26, 2, 0, 0);
  const MotorCommand c = bridge_.control(100.26, 0.02);  // 0.26 s old: braked
  EXPECT_FALSE(c.enable);
  EXPECT_EQ(c.duty_left, 0.0);
  EXPECT_EQ(c.duty_right, 0.0);
}

TEST_F(BaseBridgeTest, StaleEncodersBrake) {
  encoders(100.0, 0, 0, 0);
  bridge_.setWheelSpeeds(100.15, 0.3, 0.3);
  EXPECT_FALSE(bridge_.control(100.15, 0.02).enable);  // last sample 0.15 s ago > 0.1 s
  EXPECT_TRUE(bridge_.encodersStale(100.15));
}

TEST_F(BaseBridgeTest, SequenceNumbersIncreaseByOne) {
  const int32_t first = bridge_.control(1.0, 0.02).seq;
  EXPECT_EQ(bridge_.control(1.02, 0.02).seq, first + 1);
  EXPECT_EQ(bridge_.lastSentSeq(), first + 1);
}

TEST_F(BaseBridgeTest, NonFiniteCommandKeepsTheLastGoodOne) {
  encoders(100.0, 0, 0, 0);
  ASSERT_TRUE(bridge_.setWheelSpeeds(100.0, 0.2, 0.2));
  EXPECT_FALSE(bridge_.setWheelSpeeds(100.1, std::nan(""), 0.2));
  EXPECT_FALSE(bridge_.setTwist(100.1, 0.1, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(count("BRIDGE_BAD_COMMAND"), 2);
  encoders(100.1, 1, 0, 0);
  EXPECT_TRUE(bridge_.control(100.1, 0.02).enable);  // the good command, 0.1 s old
  encoders(100.26, 2, 0, 0);
  EXPECT_FALSE(bridge_.control(100.26, 0.02).enable);  // NaN did not refresh the timeout
}

TEST_F(BaseBridgeTest, OverSpeedIsScaledKeepingTheCurvature) {
  encoders(100.0, 0, 0, 0);
  bridge_.setWheelSpeeds(100.0, 0.5, 1.0);  // max 0.5: becomes 0.25, 0.5
  EXPECT_EQ(count("BRIDGE_CLAMPED"), 1);
  // Twist of 0.2 m/s and 1 rad/s: wheels 0.2 -+ 0.2 with b = 0.4.
  EXPECT_TRUE(bridge_.setTwist(100.0, 0.2, 1.0));
  EXPECT_EQ(count("BRIDGE_CLAMPED"), 1);
}

TEST_F(BaseBridgeTest, OutOfOrderAndDuplicatePacketsAreDroppedGapsCounted) {
  EXPECT_TRUE(encoders(100.00, 10, 0, 0).accepted);
  EXPECT_TRUE(encoders(100.01, 11, 10, 10).accepted);
  EXPECT_FALSE(encoders(100.02, 11, 20, 20).accepted);  // duplicate seq
  EXPECT_FALSE(encoders(100.02, 9, 20, 20).accepted);   // older
  EXPECT_EQ(count("BRIDGE_OUT_OF_ORDER_ENCODERS"), 2);
  EXPECT_TRUE(encoders(100.05, 15, 50, 50).accepted);  // 3 lost in between
  EXPECT_EQ(count("BRIDGE_SEQ_GAP_ENCODERS"), 3);
  EXPECT_EQ(bridge_.odometryUpdates(), 3);
}

TEST_F(BaseBridgeTest, StalePacketsAreDropped) {
  // On time for 2 s, then a packet delivered 1 s after its stamp: stale.
  for (int k = 0; k < 200; ++k) ASSERT_TRUE(encoders(100.0 + 0.01 * k, k, 0, 0).accepted);
  const auto p = encode(toLcm(EncoderSample{102.0, 200, 0, 0}));
  const PacketResult r = bridge_.onEncoderPacket(103.0, p.data(), p.size());
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.tag, "BRIDGE_STALE_ENCODERS");
  EXPECT_TRUE(encoders(102.01, 201, 0, 0).accepted);  // the next on time again
  BridgeOptions replay = options();
  replay.max_packet_age_s = 0.0;  // replaying a log: no age check
  BaseBridge b(replay);
  for (int k = 0; k < 200; ++k) {
    const auto q = encode(toLcm(EncoderSample{100.0 + 0.01 * k, k, 0, 0}));
    ASSERT_TRUE(b.onEncoderPacket(100.0 + 0.01 * k, q.data(), q.size()).accepted);
  }
  EXPECT_TRUE(b.onEncoderPacket(103.0, p.data(), p.size()).accepted);
}

TEST_F(BaseBridgeTest, AMicrocontrollerClockFromItsOwnBootIsFollowed) {
  // The microcontroller's clock started 12.5 s before the PC's reading 1000 s, and runs
  // 100 ppm slow: every packet accepted, the wheels driven, the delays 0 (a constant
  // link delay, 1 ms here, cannot be told from the clocks' offset: it stays in the stamps); then it
  // reboots (clock and counters from 0): counted, odometry goes on from the pose it had.
  bridge_.setWheelSpeeds(1000.0, 0.1, 0.1);
  int32_t ticks = 0;
  double worst_delay = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double device = 0.01 * k, pc = 1000.0 - 12.5 + device * (1.0 + 100e-6) + 12.5;
    ticks += 4;
    const auto p = encode(toLcm(EncoderSample{device, k, ticks, ticks}));
    const PacketResult r = bridge_.onEncoderPacket(pc + 0.001, p.data(), p.size());
    ASSERT_TRUE(r.accepted) << k << " " << r.tag;
    // The drift is fitted from 5 s on (before, 100 ppm is up to 0.5 ms).
    EXPECT_LT(std::abs(r.delay_s), 0.001) << k;
    if (k > 600) worst_delay = std::max(worst_delay, std::abs(r.delay_s));
    bridge_.setWheelSpeeds(pc, 0.1, 0.1);
    EXPECT_TRUE(bridge_.control(pc + 0.001, 0.01).enable) << k;
  }
  EXPECT_LT(worst_delay, 1e-4);
  const double x = bridge_.odometry().x_m;
  EXPECT_GT(x, 0.5);
  for (int k = 0; k < 100; ++k) {
    const double device = 0.01 * k, pc = 1012.0 + device;
    const auto p = encode(toLcm(EncoderSample{device, k, 4 * k, 4 * k}));
    ASSERT_TRUE(bridge_.onEncoderPacket(pc, p.data(), p.size()).accepted) << k;
  }
  EXPECT_EQ(count("BRIDGE_CLOCK_RESET_MCU"), 1);
  EXPECT_EQ(count("BRIDGE_STALE_ENCODERS"), 0);
  EXPECT_GT(bridge_.odometry().x_m, x);  // on from where it was, not from 0
  EXPECT_EQ(bridge_.mcuClock().resets(), 1);
}

TEST_F(BaseBridgeTest, DelayedAndBunchedEncoderPacketsLoseNoOdometry) {
  // 20 s of 100 Hz packets from a clock of the microcontroller's own; every second the
  // packets of 0.25 s held back and delivered together, the rest 0-20 ms late. Every one
  // is integrated: none stale, the wheel angle the last packet's ticks.
  int32_t ticks = 0;
  for (int k = 0; k < 2000; ++k) {
    const double device = 0.01 * k;
    ticks += 3;
    double arrival = 5000.0 + device + 0.001 * static_cast<double>((k * 7919) % 20);
    if (std::fmod(device, 1.0) < 0.25) arrival = 5000.0 + std::floor(device) + 0.25;
    const auto p = encode(toLcm(EncoderSample{device, k, ticks, ticks}));
    ASSERT_TRUE(bridge_.onEncoderPacket(arrival, p.data(), p.size()).accepted) << k;
  }
  EXPECT_EQ(bridge_.odometryUpdates(), 2000);
  const double rad_per_tick = 2.0 * M_PI / bridge_.options().odometry.encoder_ticks_per_rev;
  EXPECT_NEAR(bridge_.odometry().left_rad, (ticks - 3) * rad_per_tick, 1e-9);
}

TEST_F(BaseBridgeTest, GarbageNeverBecomesAMotorCommand) {
  // A twin bridge gets the same good input without the garbage: the motor commands of
  // both must be identical, field by field.
  BaseBridge twin(options());
  for (BaseBridge* b : {&bridge_, &twin}) {
    const auto p = encode(toLcm(EncoderSample{100.0, 0, 0, 0}));
    b->onEncoderPacket(100.0, p.data(), p.size());
    b->setWheelSpeeds(100.0, 0.2, 0.2);
    b->control(100.01, 0.02);
  }
  const uint8_t junk[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  EXPECT_EQ(bridge_.onEncoderPacket(100.02, junk, sizeof(junk)).tag, "LCM_FINGERPRINT");
  EXPECT_EQ(bridge_.onEncoderPacket(100.02, junk, 3).tag, "LCM_SHORT");
  EXPECT_EQ(bridge_.onStatusPacket(100.02, junk, sizeof(junk)).tag, "LCM_FINGERPRINT");
  EXPECT_EQ(bridge_.onSonarPacket(100.02, junk, sizeof(junk)).tag, "LCM_FINGERPRINT");
  auto bad = encode(toLcm(EncoderSample{100.02, 1, 1 << 30, 0}));  // a wild counter
  EXPECT_EQ(bridge_.onEncoderPacket(100.02, bad.data(), bad.size()).tag, "BRIDGE_ENCODER_JUMP");
  EXPECT_FALSE(bridge_.setWheelSpeeds(100.02, std::nan(""), 1.0));
  EXPECT_EQ(bridge_.odometryUpdates(), twin.odometryUpdates());
  EXPECT_EQ(bridge_.odometry().x_m, twin.odometry().x_m);
  const MotorCommand a = bridge_.control(100.03, 0.02), b = twin.control(100.03, 0.02);
  EXPECT_EQ(a.enable, b.enable);
  EXPECT_EQ(a.duty_left, b.duty_left);
  EXPECT_EQ(a.duty_right, b.duty_right);
}

TEST_F(BaseBridgeTest, SonarCountMustMatch) {
  SonarSweep s{100.0, 0, {1.0, 2.0}};
  auto p = encode(toLcm(s));
  EXPECT_EQ(bridge_.onSonarPacket(100.0, p.data(), p.size()).tag, "BRIDGE_SONAR_COUNT");
  s.range_m = {1.0, 2.0, 3.0};
  p = encode(toLcm(s));
  EXPECT_TRUE(bridge_.onSonarPacket(100.0, p.data(), p.size()).accepted);
  ASSERT_TRUE(bridge_.lastSonar().has_value());
  EXPECT_DOUBLE_EQ(bridge_.lastSonar()->range_m[2], 3.0);
}

TEST_F(BaseBridgeTest, StatusKeepsTheLatestAndTimesOut) {
  McuStatus st;
  st.t_s = 100.0;
  st.last_seq = 5;
  st.supply_voltage_v = 24.0;
  auto p = encode(toLcm(st));
  EXPECT_TRUE(bridge_.onStatusPacket(100.0, p.data(), p.size()).accepted);
  EXPECT_EQ(bridge_.lastStatus()->last_seq, 5);
  EXPECT_FALSE(bridge_.statusStale(100.5));
  EXPECT_TRUE(bridge_.statusStale(101.5));
  EXPECT_EQ(bridge_.onStatusPacket(100.1, p.data(), p.size()).tag, "BRIDGE_OUT_OF_ORDER_STATUS");
}

}  // namespace
}  // namespace nav_drivers
