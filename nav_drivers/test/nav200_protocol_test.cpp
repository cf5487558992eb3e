// NAV200 telegrams against bytes written out by hand from the protocol (STX, LEN, MODE,
// FUNC, data little-endian, BCC = XOR of all preceding bytes).
#include "nav_drivers/nav200_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "golden_telegrams.h"

namespace nav_drivers::nav200 {
namespace {

using Bytes = std::vector<uint8_t>;

TEST(Nav200Protocol, RequestsByHand) {
  // 02 ^ 05 ^ 'P'(50) ^ 'P'(50) = 07
  EXPECT_EQ(encode(positionRequest()), golden::kNav200PositionRequest);
  EXPECT_EQ(encode(standbyRequest()), (Bytes{0x02, 0x05, 'S', 'A', 0x02 ^ 0x05 ^ 'S' ^ 'A'}));
  EXPECT_EQ(encode(positioningModeRequest()),
            (Bytes{0x02, 0x05, 'P', 'A', 0x02 ^ 0x05 ^ 'P' ^ 'A'}));
  EXPECT_EQ(encode(downloadModeRequest()), (Bytes{0x02, 0x05, 'D', 'A', 0x02 ^ 0x05 ^ 'D' ^ 'A'}));
  // Pv with vx = 0.3 m/s (300 = 2C 01), vy = -0.1 m/s (-100 = 9C FF)
  EXPECT_EQ(encode(positionWithSpeedRequest(0.3, -0.1)), golden::kNav200PositionWithSpeedRequest);
  // DR: layer 0, reflector 7 at (1.5 m, -0.25 m): 1500 = DC 05 00 00, -250 = 06 FF FF FF
  const Bytes dr = encode(downloadReflectorRequest(0, 7, 1.5, -0.25));
  EXPECT_EQ(Bytes(dr.begin(), dr.end() - 1), (Bytes{0x02, 0x0F, 'D', 'R', 0x00, 0x07, 0xDC, 0x05,
                                                    0x00, 0x00, 0x06, 0xFF, 0xFF, 0xFF}));
}

TEST(Nav200Protocol, PositionReplyByHand) {
  // x = 1000 mm, y = -2 mm, heading 16384 (pi/2), quality 80, 5 reflectors; LEN 17; BCC EC.
  const Bytes& reply = golden::kNav200PositionReply;
  Parser parser;
  const auto telegrams = parser.feed(reply.data(), reply.size());
  ASSERT_EQ(telegrams.size(), 1U);
  const auto p = decodePosition(telegrams[0]);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->x_m, 1.0);
  EXPECT_DOUBLE_EQ(p->y_m, -0.002);
  EXPECT_DOUBLE_EQ(p->heading_rad, M_PI / 2);
  EXPECT_EQ(p->quality, 80);
  EXPECT_EQ(p->reflectors, 5);
  EXPECT_TRUE(p->valid());
  EXPECT_EQ(encode(positionReply(*p)), reply);
}

TEST(Nav200Protocol, InvalidQualityFlags) {
  Position p;
  p.reflectors = 5;
  p.quality = kQualityNoPosition;
  EXPECT_FALSE(p.valid());
  p.quality = kQualityInvalid;
  EXPECT_FALSE(p.valid());
  p.quality = 50;
  p.reflectors = 2;  // fewer than three reflectors: no fix
  EXPECT_FALSE(p.valid());
}

TEST(Nav200Protocol, ErrorTelegramIsSpelledOut) {
  // 'P','E' after command 'P': class 4 spurious measurement, group 7 positioning, code 4
  const Bytes bytes{0x02, 0x09, 'P',
                    'E',  'P',  0x04,
                    0x07, 0x04, 0x02 ^ 0x09 ^ 'P' ^ 'E' ^ 'P' ^ 0x04 ^ 0x07 ^ 0x04};
  Parser parser;
  const auto t = parser.feed(bytes.data(), bytes.size());
  ASSERT_EQ(t.size(), 1U);
  const auto e = decodeError(t[0]);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(describe(*e),
            "positioning mode: reflector not available (class: spurious measurement, after 'P')");
  EXPECT_FALSE(decodePosition(t[0]).has_value());
  EXPECT_EQ(describe(Error{'X', 99, 99, 99}),
            "unknown (99): unknown (99) (class: unknown (99), after 'X')");
}

TEST(Nav200Protocol, ParserResynchronisesAfterGarbageAndSplits) {
  const Bytes good = encode(positionReply(Position{2.0, 3.0, 0.5, 90, 6}));
  Bytes stream{0xFF, 0x02, 0x01, 0x00, 0x13, 0x02};  // noise, a too-short LEN, noise
  Bytes corrupt = good;
  corrupt[6] ^= 0x01;  // a data bit: the BCC no longer matches
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  stream.insert(stream.end(), good.begin(), good.end());
  stream.insert(stream.end(), good.begin(), good.begin() + 7);  // truncated, rest later
  Parser parser;
  std::vector<Telegram> got;
  for (size_t i = 0; i < stream.size(); i += 3) {  // in 3-byte pieces
    const auto part = parser.feed(stream.data() + i, std::min<size_t>(3, stream.size() - i));
    got.insert(got.end(), part.begin(), part.end());
  }
  ASSERT_EQ(got.size(), 1U);
  EXPECT_NEAR(decodePosition(got[0])->x_m, 2.0, 1e-12);
  EXPECT_GE(parser.badChecksums(), 1);
  EXPECT_GT(parser.skippedBytes(), 0);
  const auto rest = parser.feed(good.data() + 7, good.size() - 7);
  ASSERT_EQ(rest.size(), 1U);
  EXPECT_EQ(parser.buffered(), 0U);
}

TEST(Nav200Protocol, OversizedDataIsRefused) {
  Telegram t{'S', 'X', Bytes(251, 0)};
  EXPECT_THROW(encode(t), std::length_error);
}

}  // namespace
}  // namespace nav_drivers::nav200
