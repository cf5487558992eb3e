#include "nav_drivers/lcm_packets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace nav_drivers {
namespace {

std::vector<uint8_t> bigEndian(uint64_t v, int bytes) {
  std::vector<uint8_t> out;
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  return out;
}

void append(std::vector<uint8_t>* a, const std::vector<uint8_t>& b) {
  a->insert(a->end(), b.begin(), b.end());
}

/// An encoder packet written out by hand: fingerprint, utime, seq, left, right, all
/// big-endian (LCM's wire format).
std::vector<uint8_t> handEncoders(int64_t utime, int32_t seq, int32_t left, int32_t right) {
  std::vector<uint8_t> p =
      bigEndian(static_cast<uint64_t>(nav_lcm::wheel_encoders_t::getHash()), 8);
  append(&p, bigEndian(static_cast<uint64_t>(utime), 8));
  append(&p, bigEndian(static_cast<uint32_t>(seq), 4));
  append(&p, bigEndian(static_cast<uint32_t>(left), 4));
  append(&p, bigEndian(static_cast<uint32_t>(right), 4));
  return p;
}

TEST(LcmPackets, EncodersFromHandWrittenBytes) {
  const auto p = handEncoders(1700000000123456, 42, -5, 0x01020304);
  const auto r = decodeEncoders(p.data(), p.size());
  ASSERT_TRUE(std::holds_alternative<EncoderSample>(r));
  const auto& e = std::get<EncoderSample>(r);
  EXPECT_NEAR(e.t_s, 1700000000.123456, 1e-6);
  EXPECT_EQ(e.seq, 42);
  EXPECT_EQ(e.left_ticks, -5);
  EXPECT_EQ(e.right_ticks, 0x01020304);
  // The generated encoder writes the same bytes.
  EXPECT_EQ(encode(toLcm(e)), p);
}

TEST(LcmPackets, ShortTruncatedAndTrailingBytesAreRefused) {
  auto p = handEncoders(1, 2, 3, 4);
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(p.data(), 5)), PacketError::kShort);
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(p.data(), p.size() - 1)), PacketError::kShort);
  p.push_back(0);
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(p.data(), p.size())), PacketError::kMalformed);
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(nullptr, 0)), PacketError::kShort);
}

TEST(LcmPackets, AnotherTypesFingerprintIsRefused) {
  SonarSweep s;
  s.range_m = {1.0, 2.0};
  const auto p = encode(toLcm(s));
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(p.data(), p.size())), PacketError::kFingerprint);
  EXPECT_EQ(std::get<PacketError>(decodeStatus(p.data(), p.size())), PacketError::kFingerprint);
  auto q = handEncoders(1, 2, 3, 4);
  q[3] ^= 0x10;  // one bit of the fingerprint
  EXPECT_EQ(std::get<PacketError>(decodeEncoders(q.data(), q.size())), PacketError::kFingerprint);
}

TEST(LcmPackets, SonarCountIsCheckedBeforeAnyAllocation) {
  SonarSweep s;
  s.t_s = 10.0;
  s.seq = 3;
  s.range_m = {0.5, std::numeric_limits<double>::infinity(),
               -std::numeric_limits<double>::infinity()};
  auto p = encode(toLcm(s));
  const auto ok = decodeSonar(p.data(), p.size());
  ASSERT_TRUE(std::holds_alternative<SonarSweep>(ok));
  EXPECT_EQ(std::get<SonarSweep>(ok).range_m.size(), 3U);
  EXPECT_TRUE(std::isinf(std::get<SonarSweep>(ok).range_m[1]));
  // count = -1 (0xffff): the generated decoder would resize a vector to 2^64 - 1.
  p[20] = 0xff;
  p[21] = 0xff;
  EXPECT_EQ(std::get<PacketError>(decodeSonar(p.data(), p.size())), PacketError::kMalformed);
  p[20] = 0x00;
  p[21] = 0x41;  // 65 > kMaxSonarCount
  EXPECT_EQ(std::get<PacketError>(decodeSonar(p.data(), p.size())), PacketError::kMalformed);
  p[21] = 0x04;  // says 4, carries 3
  EXPECT_EQ(std::get<PacketError>(decodeSonar(p.data(), p.size())), PacketError::kShort);
}

TEST(LcmPackets, NonFiniteAndOutOfRangeValuesAreRefused) {
  MotorCommand c;
  c.enable = true;
  c.duty_left = std::numeric_limits<double>::quiet_NaN();
  auto p = encode(toLcm(c));
  EXPECT_EQ(std::get<PacketError>(decodeMotorCommand(p.data(), p.size())), PacketError::kNonFinite);
  c.duty_left = 1.5;
  p = encode(toLcm(c));
  EXPECT_EQ(std::get<PacketError>(decodeMotorCommand(p.data(), p.size())),
            PacketError::kOutOfRange);
  SonarSweep s;
  s.range_m = {1.0, std::nan("")};
  p = encode(toLcm(s));
  EXPECT_EQ(std::get<PacketError>(decodeSonar(p.data(), p.size())), PacketError::kNonFinite);
  s.range_m = {-0.5};
  p = encode(toLcm(s));
  EXPECT_EQ(std::get<PacketError>(decodeSonar(p.data(), p.size())), PacketError::kOutOfRange);
  McuStatus st;
  st.supply_voltage_v = std::numeric_limits<double>::infinity();
  p = encode(toLcm(st));
  EXPECT_EQ(std::get<PacketError>(decodeStatus(p.data(), p.size())), PacketError::kNonFinite);
  SimWheels w;
  w.left_mps = std::nan("");
  p = encode(toLcm(w));
  EXPECT_EQ(std::get<PacketError>(decodeSimWheels(p.data(), p.size())), PacketError::kNonFinite);
}

// Found by the fuzzer (lcm_packets_fuzzer): a boolean byte other than 0 / 1 was read as
// true, so a broken packet could enable the motors or report a tripped watchdog.
TEST(LcmPackets, ABooleanByteOtherThanZeroOrOneIsRefused) {
  MotorCommand c;
  c.enable = false;
  auto p = encode(toLcm(c));
  ASSERT_EQ(p[20], 0);  // enable: after fingerprint (8), utime (8), seq (4)
  p[20] = 0x46;
  EXPECT_EQ(std::get<PacketError>(decodeMotorCommand(p.data(), p.size())), PacketError::kMalformed);
  p[20] = 1;
  EXPECT_TRUE(std::get<MotorCommand>(decodeMotorCommand(p.data(), p.size())).enable);
  McuStatus st;
  p = encode(toLcm(st));
  ASSERT_EQ(p[20], 0);  // watchdog_tripped: after fingerprint, utime, last_seq
  p[20] = 0xFF;
  EXPECT_EQ(std::get<PacketError>(decodeStatus(p.data(), p.size())), PacketError::kMalformed);
}

TEST(LcmPackets, TranslatorsRoundTripFieldByField) {
  MotorCommand c{12.5, 7, true, -0.25, 0.75};
  const auto c2 = fromLcm(toLcm(c));
  EXPECT_DOUBLE_EQ(c2.t_s, c.t_s);
  EXPECT_EQ(c2.seq, c.seq);
  EXPECT_EQ(c2.enable, c.enable);
  EXPECT_DOUBLE_EQ(c2.duty_left, c.duty_left);
  EXPECT_DOUBLE_EQ(c2.duty_right, c.duty_right);
  McuStatus s{3.25, 99, true, 5, 23.5, 1000, 4};
  const auto s2 = fromLcm(toLcm(s));
  EXPECT_DOUBLE_EQ(s2.t_s, s.t_s);
  EXPECT_EQ(s2.last_seq, 99);
  EXPECT_TRUE(s2.watchdog_tripped);
  EXPECT_EQ(s2.fault_flags, 5);
  EXPECT_DOUBLE_EQ(s2.supply_voltage_v, 23.5);
  EXPECT_EQ(s2.commands_applied, 1000);
  EXPECT_EQ(s2.commands_rejected, 4);
  SimWheels w{1.0, 0.125, -0.5};
  const auto w2 = fromLcm(toLcm(w));
  EXPECT_DOUBLE_EQ(w2.left_mps, 0.125);
  EXPECT_DOUBLE_EQ(w2.right_mps, -0.5);
  EXPECT_EQ(toUtime(1.000001), 1000001);
  EXPECT_DOUBLE_EQ(fromUtime(2500000), 2.5);
}

TEST(LcmPackets, TagsAreStable) {
  EXPECT_STREQ(tag(PacketError::kShort), "LCM_SHORT");
  EXPECT_STREQ(tag(PacketError::kFingerprint), "LCM_FINGERPRINT");
  EXPECT_STREQ(tag(PacketError::kMalformed), "LCM_MALFORMED");
  EXPECT_STREQ(tag(PacketError::kNonFinite), "LCM_NON_FINITE");
  EXPECT_STREQ(tag(PacketError::kOutOfRange), "LCM_OUT_OF_RANGE");
}

}  // namespace
}  // namespace nav_drivers
