// LMS2xx telegrams against published bytes (the LMS2xx manual's examples, as every LMS291
// program sends them) and hand-built scans.
#include "nav_drivers/lms2xx_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "golden_telegrams.h"

namespace nav_drivers::lms2xx {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(Lms2xxProtocol, RequestsMatchThePublishedBytes) {
  EXPECT_EQ(encode(changeModeRequest(kModeContinuous)), golden::kLmsContinuousRequest);
  EXPECT_EQ(encode(changeModeRequest(0x25)),  // stop continuous output
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08}));
  EXPECT_EQ(encode(changeModeRequest(*baudModeByte(500000))),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x48, 0x58, 0x08}));
  EXPECT_EQ(encode(changeModeRequest(*baudModeByte(9600))),
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x20, 0x42, 0x52, 0x08}));
  EXPECT_EQ(encode(Telegram{kAddressHost, 0x30, {0x01}}),  // one scan
            (Bytes{0x02, 0x00, 0x02, 0x00, 0x30, 0x01, 0x31, 0x18}));
  EXPECT_FALSE(baudModeByte(57600).has_value());
}

TEST(Lms2xxProtocol, ModeChangeAcknowledgement) {
  // ACK, then the sensor's 0xA0 reply (status 0x00, 0x10), CRC 0A16.
  const Bytes& bytes = golden::kLmsModeChangeReply;
  Parser parser;
  const auto t = parser.feed(bytes.data(), bytes.size());
  ASSERT_EQ(t.size(), 1U);
  EXPECT_EQ(t[0].address, kAddressSensor);
  EXPECT_EQ(t[0].command, kReplyChangeMode);
  EXPECT_EQ(t[0].data, (Bytes{0x00, 0x10}));
  EXPECT_EQ(parser.acks(), 1);
}

TEST(Lms2xxProtocol, ScanReplyByHand) {
  // 3 values in mm (info 0x4003): 1000 mm, 8191 (no return), 250 mm; status 0x10.
  Telegram t{kAddressSensor, kReplyScan, {0x03, 0x40, 0xE8, 0x03, 0xFF, 0x1F, 0xFA, 0x00, 0x10}};
  const auto s = decodeScan(t);
  ASSERT_TRUE(s.has_value());
  ASSERT_EQ(s->range_m.size(), 3U);
  EXPECT_DOUBLE_EQ(s->range_m[0], 1.0);
  EXPECT_TRUE(std::isinf(s->range_m[1]));
  EXPECT_DOUBLE_EQ(s->range_m[2], 0.25);
  EXPECT_TRUE(s->millimetres);
  EXPECT_EQ(s->status, 0x10);
  EXPECT_EQ(scanReply({1.0, INFINITY, 0.25}).data, t.data);
  // The whole telegram, framing and CRC included, parsed from the golden bytes.
  Parser parser;
  const auto& g = golden::kLmsThreeValueScan;
  const auto parsed = parser.feed(g.data(), g.size());
  ASSERT_EQ(parsed.size(), 1U);
  EXPECT_EQ(parsed[0].address, kAddressSensor);
  EXPECT_EQ(parsed[0].command, kReplyScan);
  EXPECT_EQ(parsed[0].data, t.data);
  EXPECT_EQ(encode(scanReply({1.0, INFINITY, 0.25})), g);
  t.data.pop_back();  // count and size disagree
  EXPECT_FALSE(decodeScan(t).has_value());
  Telegram cm{kAddressSensor, kReplyScan, {0x01, 0x00, 0x64, 0x00, 0x10}};  // 100 cm
  EXPECT_DOUBLE_EQ(decodeScan(cm)->range_m[0], 1.0);
}

TEST(Lms2xxProtocol, ParserSkipsGarbageAndBadCrc) {
  const Bytes good = encode(scanReply(std::vector<double>(181, 2.0)));
  Bytes corrupt = good;
  corrupt[10] ^= 0x40;
  Bytes stream{0x55, 0x02, 0x80};  // noise and a header cut short by more noise
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), good.begin(), good.end());
  Parser parser;
  std::vector<Telegram> got;
  for (size_t i = 0; i < stream.size(); i += 50) {
    const auto part = parser.feed(stream.data() + i, std::min<size_t>(50, stream.size() - i));
    got.insert(got.end(), part.begin(), part.end());
  }
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(decodeScan(got[0])->range_m.size(), 181U);
  EXPECT_GE(parser.badChecksums(), 1);
}

}  // namespace
}  // namespace nav_drivers::lms2xx
