// NAV350 CoLa-A telegrams against bytes written out by hand from the telegram listing,
// bad answers, and the byte-stream parser's resynchronisation.
#include "nav_drivers/nav350_protocol.h"

#include <gtest/gtest.h>

#include <string>

#include "golden_telegrams.h"

namespace nav_drivers::nav350 {
namespace {

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

Tokens parseOne(const std::string& s) {
  Parser p;
  const auto b = bytes(s);
  auto out = p.feed(b.data(), b.size());
  EXPECT_EQ(out.size(), 1u) << s;
  return out.empty() ? Tokens{} : out[0];
}

using golden::kNav350LandmarkAnswer;  // two reflectors, field by field in golden_telegrams.h

TEST(Nav350, RequestsAreTheListedBytes) {
  EXPECT_EQ(encode(changeStateRequest(kStateLandmark)), bytes("\x02sMN mNEVAChangeState 3\x03"));
  EXPECT_EQ(encode(landmarkDataRequest(true, 0)), bytes(golden::kNav350LandmarkRequest));
  EXPECT_EQ(encode(landmarkDataRequest(false, 2)), bytes("\x02sMN mNLMDGetData 0 2\x03"));
  EXPECT_THROW(encode({"sMN", "two words"}), std::invalid_argument);
  EXPECT_THROW(encode({"sMN", ""}), std::invalid_argument);
}

TEST(Nav350, NumbersAreHexOrSignedDecimal) {
  EXPECT_EQ(parseNumber("1F40"), 8000);
  EXPECT_EQ(parseNumber("1f40"), 8000);
  EXPECT_EQ(parseNumber("+1500"), 1500);
  EXPECT_EQ(parseNumber("-200"), -200);
  EXPECT_EQ(parseNumber("0"), 0);
  EXPECT_FALSE(parseNumber(""));
  EXPECT_FALSE(parseNumber("+"));
  EXPECT_FALSE(parseNumber("12G"));
  EXPECT_FALSE(parseNumber("+12A"));
  EXPECT_FALSE(parseNumber("1234567890ABCDEF0"));  // over 60 bits
  EXPECT_EQ(hex(8000), "1F40");
  EXPECT_EQ(hex(0), "0");
  EXPECT_EQ(decimal(-35), "-35");
  EXPECT_EQ(decimal(7), "+7");
}

TEST(Nav350, DecodesAHandWrittenLandmarkAnswer) {
  const auto d = decodeLandmarkData(parseOne(kNav350LandmarkAnswer));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->error, 0);
  EXPECT_EQ(d->wait, 1);
  ASSERT_EQ(d->reflectors.size(), 2u);
  const auto& a = d->reflectors[0];
  EXPECT_FALSE(a.has_cartesian);
  EXPECT_TRUE(a.has_polar);
  EXPECT_EQ(a.dist_mm, 8000);
  EXPECT_EQ(a.phi_mdeg, 90000);
  EXPECT_TRUE(a.has_optional);
  EXPECT_EQ(a.local_id, 1);
  EXPECT_EQ(a.global_id, 7);
  EXPECT_EQ(a.quality, 90);
  EXPECT_EQ(a.timestamp_ms, 1000);
  EXPECT_EQ(a.size_mm, 80);
  EXPECT_EQ(a.hit_count, 12);
  EXPECT_EQ(a.mean_echo, 100);
  const auto& b = d->reflectors[1];
  EXPECT_TRUE(b.has_cartesian);
  EXPECT_EQ(b.x_mm, 1500);
  EXPECT_EQ(b.y_mm, -200);
  EXPECT_EQ(b.dist_mm, 5000);
  EXPECT_EQ(b.phi_mdeg, 180000);
  EXPECT_FALSE(b.has_optional);
}

TEST(Nav350, RefusesBrokenLandmarkAnswers) {
  const std::string good = kNav350LandmarkAnswer;
  const auto broken = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return decodeLandmarkData(parseOne(s));
  };
  EXPECT_FALSE(broken(" 2BF20 0 0\x03", " 2BF20 0\x03"));  // last field missing
  EXPECT_FALSE(broken("1 0 2 0 1", "1 0 9 0 1"));          // count beyond the tokens
  EXPECT_FALSE(broken("1F40", "1X40"));                    // not a number
  EXPECT_FALSE(broken("0 1 1F40", "2 1 1F40"));            // a flag that is not 0 / 1
  EXPECT_FALSE(broken("15F90", "57E41"));                  // phi beyond 360000 mdeg
  EXPECT_FALSE(broken("1F40", "-1"));                      // a negative distance
  // Found by the fuzzer: a negative header field (it would not encode back).
  EXPECT_FALSE(decodeLandmarkData(parseOne("\x02sAN mNLMDGetData 1 +51100 -201388 2BF20 0 0\x03")));
  EXPECT_FALSE(decodeLandmarkData(parseOne("\x02sAN mNPOSGetData 0 0\x03")));
  EXPECT_FALSE(decodeLandmarkData(parseOne("\x02sAN mNLMDGetData\x03")));
}

TEST(Nav350, ChangeStateAndRefusals) {
  const auto a = decodeChangeState(parseOne("\x02sAN mNEVAChangeState 0 3\x03"));
  ASSERT_TRUE(a);
  EXPECT_EQ(a->error, 0);
  EXPECT_EQ(a->state, 3);
  EXPECT_FALSE(decodeChangeState(parseOne("\x02sAN mNEVAChangeState 0\x03")));
  EXPECT_EQ(encode(changeStateAnswer({0, 3})), bytes("\x02sAN mNEVAChangeState 0 3\x03"));
  EXPECT_EQ(decodeRefusal(parseOne("\x02sFA 2\x03")), 2);
  EXPECT_FALSE(decodeRefusal(parseOne("\x02sFA\x03")));
  EXPECT_NE(describeError(2).find("unknown method"), std::string::npos);
  EXPECT_NE(describeError(4).find("current state"), std::string::npos);
  EXPECT_NE(describeError(999).find("(999)"), std::string::npos);
}

TEST(Nav350, AnswerRoundTrip) {
  LandmarkData d;
  d.wait = 1;
  for (int i = 0; i < 5; ++i) {
    Reflector f;
    f.has_polar = true;
    f.dist_mm = 1000 + 37LL * i;
    f.phi_mdeg = 71000LL * i;
    f.has_optional = i % 2 == 0;
    f.global_id = i + 1;
    f.quality = 80;
    d.reflectors.push_back(f);
  }
  const auto e = encode(landmarkDataAnswer(d));
  Parser p;
  const auto t = p.feed(e.data(), e.size());
  ASSERT_EQ(t.size(), 1u);
  const auto back = decodeLandmarkData(t[0]);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->reflectors.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(back->reflectors[static_cast<size_t>(i)].dist_mm, 1000 + 37 * i);
    EXPECT_EQ(back->reflectors[static_cast<size_t>(i)].phi_mdeg, 71000 * i);
    EXPECT_EQ(back->reflectors[static_cast<size_t>(i)].has_optional, i % 2 == 0);
  }
}

TEST(Nav350Parser, ResynchronisesAfterGarbage) {
  Parser p;
  // Noise, a telegram cut short by the next STX, one with a control byte in it, then a
  // good one delivered a byte at a time.
  const std::string stream = std::string("zz\x01\xff") + "\x02sAN mNEVACha" +
                             "\x02sAN mNEV\x07"
                             "AChangeState 0 3\x03" +
                             "\x02sAN mNEVAChangeState 0 3\x03";
  std::vector<Tokens> got;
  for (const char c : stream) {
    const auto b = static_cast<uint8_t>(c);
    for (auto& t : p.feed(&b, 1)) got.push_back(t);
  }
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(decodeChangeState(got[0]));
  EXPECT_EQ(p.droppedTelegrams(), 2);
  EXPECT_GT(p.skippedBytes(), 4);
}

TEST(Nav350Parser, DropsAnOverlongTelegram) {
  Parser p;
  std::string s = "\x02";
  s += std::string(kMaxTelegram + 10, 'A');
  s += "\x03\x02sFA 5\x03";
  const auto b = bytes(s);
  const auto got = p.feed(b.data(), b.size());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(decodeRefusal(got[0]), 5);
  EXPECT_EQ(p.droppedTelegrams(), 1);
}

}  // namespace
}  // namespace nav_drivers::nav350
