// Each translator through a real LCM instance (memq://, in process): encode with the
// generated C++ type, publish, receive the raw bytes, decode with the checked decoders.
#include "nav_drivers/lcm_packets.h"
#include "nav_drivers/lcm_raw.h"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace nav_drivers {
namespace {

class Memq : public ::testing::Test {
 protected:
  Memq() : lcm_("memq://") {}
  void SetUp() override {
    ASSERT_TRUE(lcm_.good());
    subscribeRaw<Memq, &Memq::onRaw>(lcm_, ".*", this);
  }
  void onRaw(const lcm_recv_buf_t* rbuf, const char* channel) {
    const auto* b = static_cast<const uint8_t*>(rbuf->data);
    received_.emplace_back(channel, std::vector<uint8_t>(b, b + rbuf->data_size));
  }
  template <class T>
  std::vector<uint8_t> roundTrip(const std::string& channel, const T& msg) {
    received_.clear();
    EXPECT_EQ(lcm_.publish(channel, &msg), 0);
    EXPECT_GT(lcm_.handleTimeout(1000), 0);
    EXPECT_EQ(received_.size(), 1U);
    if (received_.empty()) return {};
    EXPECT_EQ(received_[0].first, channel);
    return received_[0].second;
  }
  lcm::LCM lcm_;
  std::vector<std::pair<std::string, std::vector<uint8_t>>> received_;
};

TEST_F(Memq, MotorCommand) {
  const MotorCommand c{1700000000.5, 123, true, 0.25, -0.5};
  const auto bytes = roundTrip(Channels{}.motor_command, toLcm(c));
  const auto r = decodeMotorCommand(bytes.data(), bytes.size());
  ASSERT_TRUE(std::holds_alternative<MotorCommand>(r));
  const auto& d = std::get<MotorCommand>(r);
  EXPECT_DOUBLE_EQ(d.t_s, c.t_s);
  EXPECT_EQ(d.seq, 123);
  EXPECT_TRUE(d.enable);
  EXPECT_DOUBLE_EQ(d.duty_left, 0.25);
  EXPECT_DOUBLE_EQ(d.duty_right, -0.5);
}

TEST_F(Memq, Encoders) {
  const EncoderSample e{1700000000.25, 9, -123456, 654321};
  const auto bytes = roundTrip(Channels{}.encoders, toLcm(e));
  const auto r = decodeEncoders(bytes.data(), bytes.size());
  ASSERT_TRUE(std::holds_alternative<EncoderSample>(r));
  EXPECT_EQ(std::get<EncoderSample>(r).left_ticks, -123456);
  EXPECT_EQ(std::get<EncoderSample>(r).right_ticks, 654321);
  EXPECT_EQ(std::get<EncoderSample>(r).seq, 9);
}

TEST_F(Memq, Sonar) {
  SonarSweep s{1700000000.0, 4, {0.5, 1.25, std::numeric_limits<double>::infinity()}};
  const auto bytes = roundTrip(Channels{}.sonar, toLcm(s));
  const auto r = decodeSonar(bytes.data(), bytes.size());
  ASSERT_TRUE(std::holds_alternative<SonarSweep>(r));
  const auto& d = std::get<SonarSweep>(r);
  ASSERT_EQ(d.range_m.size(), 3U);
  EXPECT_DOUBLE_EQ(d.range_m[1], 1.25);
  EXPECT_TRUE(std::isinf(d.range_m[2]));
}

TEST_F(Memq, Status) {
  const McuStatus st{1700000000.0, 77, true, 3, 22.5, 500, 2};
  const auto bytes = roundTrip(Channels{}.status, toLcm(st));
  const auto r = decodeStatus(bytes.data(), bytes.size());
  ASSERT_TRUE(std::holds_alternative<McuStatus>(r));
  const auto& d = std::get<McuStatus>(r);
  EXPECT_EQ(d.last_seq, 77);
  EXPECT_TRUE(d.watchdog_tripped);
  EXPECT_EQ(d.fault_flags, 3);
  EXPECT_DOUBLE_EQ(d.supply_voltage_v, 22.5);
}

TEST_F(Memq, SimWheels) {
  const SimWheels w{1700000000.0, 0.3, -0.1};
  const auto bytes = roundTrip(Channels{}.sim_wheels, toLcm(w));
  const auto r = decodeSimWheels(bytes.data(), bytes.size());
  ASSERT_TRUE(std::holds_alternative<SimWheels>(r));
  EXPECT_DOUBLE_EQ(std::get<SimWheels>(r).left_mps, 0.3);
}

TEST_F(Memq, AWrongTypeOnAChannelIsRefusedByFingerprint) {
  const auto bytes = roundTrip(Channels{}.encoders, toLcm(McuStatus{}));
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(bytes.data(), bytes.size())),
            PacketError::kFingerprint);
}

}  // namespace
}  // namespace nav_drivers
