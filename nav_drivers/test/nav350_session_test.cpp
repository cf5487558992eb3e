// Nav350Session against a fake landmark-mode device on a fake port: the landmark state,
// one scan per request with ranges, bearings (offset, wrapped) and ids, the refusals and
// error codes that are not a scan, and the timeouts that close the port.
#include "nav_drivers/nav350_session.h"

#include <gtest/gtest.h>
#include <nav_world/common.h>

#include <string>
#include <vector>

#include "fake_port.h"

namespace nav_drivers {
namespace {

using testing::FakePort;
using Bytes = FakePort::Bytes;

nav350::Reflector reflector(long long dist_mm, long long phi_mdeg, long long global_id) {
  nav350::Reflector r;
  r.has_polar = true;
  r.dist_mm = dist_mm;
  r.phi_mdeg = phi_mdeg;
  r.has_optional = true;
  r.global_id = global_id;
  return r;
}

struct FakeNav350 {
  nav350::LandmarkData data;
  int state = nav350::kStateStandby;
  int refuse_state_with = 0;  ///< > 0: the state change answers this error code
  bool silent = false;
  std::vector<nav350::Tokens> requests;
  nav350::Parser parser;

  FakeNav350() {
    data.wait = 1;
    data.reflectors = {reflector(2500, 90000, 7), reflector(4000, 359000, 3)};
  }
  Bytes operator()(const Bytes& bytes) {
    Bytes out;
    for (auto& t : parser.feed(bytes.data(), bytes.size())) {
      requests.push_back(t);
      if (silent) continue;
      nav350::Tokens answer;
      if (t.size() == 3 && t[1] == "mNEVAChangeState") {
        if (refuse_state_with == 0) state = static_cast<int>(*nav350::parseNumber(t[2]));
        answer = nav350::changeStateAnswer({refuse_state_with, state});
      } else if (t[1] == "mNLMDGetData" && state == nav350::kStateLandmark) {
        answer = nav350::landmarkDataAnswer(data);
      } else {
        answer = {"sFA", "4"};
      }
      const auto b = nav350::encode(answer);
      out.insert(out.end(), b.begin(), b.end());
    }
    return out;
  }
};

struct Fixture {
  FakePort port;
  FakeNav350 device;
  std::vector<std::string> warnings;
  Nav350SessionOptions options;

  Fixture() { options.reply_timeout_s = 0.05; }
  Nav350Session make() {
    port.device = [this](const Bytes& b) { return device(b); };
    return {port, options, [this](const std::string& tag, const std::string& text) {
              warnings.push_back(tag + ": " + text);
            }};
  }
};

TEST(Nav350Session, ConnectPutsTheDeviceInTheLandmarkState) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  ASSERT_EQ(f.device.requests.size(), 1U);
  EXPECT_EQ(f.device.requests[0], (nav350::Tokens{"sMN", "mNEVAChangeState", "3"}));
  EXPECT_EQ(f.device.state, nav350::kStateLandmark);
}

TEST(Nav350Session, ARefusedStateIsWarnedWithItsCode) {
  Fixture f;
  f.device.refuse_state_with = 2;
  auto s = f.make();
  EXPECT_FALSE(s.connect());
  EXPECT_EQ(f.device.requests.size(), 3U);
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_EQ(f.warnings[0], "NAV350_INIT: landmark state refused (error 2, state 1)");
  EXPECT_EQ(s.counts().at("NAV350_RECONNECT"), 1);
}

TEST(Nav350Session, AScanHoldsRangesBearingsAndIds) {
  Fixture f;
  f.options.use_device_ids = true;
  f.options.angle_offset_rad = nav_world::kPi / 180.0;  // +1 deg: 359 deg wraps to 0
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  const auto scan = s.requestLandmarks();
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(f.device.requests.back(), (nav350::Tokens{"sMN", "mNLMDGetData", "1", "0"}));
  ASSERT_EQ(scan->range_m.size(), 2U);
  EXPECT_DOUBLE_EQ(scan->range_m[0], 2.5);
  EXPECT_DOUBLE_EQ(scan->range_m[1], 4.0);
  EXPECT_NEAR(scan->bearing_rad[0], 91.0 * nav_world::kRadPerDeg, 1e-12);
  EXPECT_NEAR(scan->bearing_rad[1], 0.0, 1e-12);
  EXPECT_EQ(scan->id, (std::vector<int>{7, 3}));
}

TEST(Nav350Session, WithoutDeviceIdsTheLocalizerAssociates) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  const auto scan = s.requestLandmarks();
  ASSERT_TRUE(scan.has_value());
  EXPECT_EQ(scan->id, (std::vector<int>{-1, -1}));
}

TEST(Nav350Session, AReflectorWithoutPolarDataIsLeftOutAndCounted) {
  Fixture f;
  f.device.data.reflectors[0].has_polar = false;
  f.device.data.reflectors[0].has_cartesian = true;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  const auto scan = s.requestLandmarks();
  ASSERT_TRUE(scan.has_value());
  ASSERT_EQ(scan->range_m.size(), 1U);
  EXPECT_DOUBLE_EQ(scan->range_m[0], 4.0);
  EXPECT_EQ(s.counts().at("NAV350_NO_POLAR"), 1);
}

TEST(Nav350Session, AnErrorCodeAndARefusalAreNotAScan) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.device.data.error = 1;
  EXPECT_FALSE(s.requestLandmarks().has_value());
  EXPECT_EQ(s.counts().at("NAV350_DATA_ERROR"), 1);
  f.device.data.error = 0;
  f.device.state = nav350::kStateStandby;  // the device left the landmark state: sFA 4
  EXPECT_FALSE(s.requestLandmarks().has_value());
  EXPECT_EQ(s.counts().at("NAV350_REFUSED"), 1);
  EXPECT_EQ(f.warnings.back().rfind("NAV350_DEVICE_ERROR: mNLMDGetData refused: ", 0), 0U)
      << f.warnings.back();
  EXPECT_TRUE(s.connected());  // a refusal is an answer
}

TEST(Nav350Session, FiveUnansweredRequestsCloseThePort) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.device.silent = true;
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(s.requestLandmarks().has_value());
  EXPECT_FALSE(s.connected());
  EXPECT_EQ(s.counts().at("NAV350_TIMEOUT"), 5);
  f.device.silent = false;
  ASSERT_TRUE(s.connect());
  EXPECT_TRUE(s.requestLandmarks().has_value());
}

TEST(Nav350Session, GarbageBetweenTelegramsIsDroppedAndCounted) {
  Fixture f;
  auto s = f.make();
  f.port.device = [&f](const Bytes& b) {
    Bytes out{'x', 0x02, 's', 'A', 'N'};  // a telegram cut short by the next STX
    const Bytes reply = f.device(b);
    out.insert(out.end(), reply.begin(), reply.end());
    return out;
  };
  f.port.piece = 7;
  ASSERT_TRUE(s.connect());
  EXPECT_TRUE(s.requestLandmarks().has_value());
  const auto c = s.counts();
  EXPECT_EQ(c.at("NAV350_DROPPED_TELEGRAMS"), 2);
  // Per exchange: x skipped (1), the cut telegram dropped with its STX and 3 bytes (4).
  EXPECT_EQ(c.at("NAV350_SKIPPED_BYTES"), 10);
}

TEST(Nav350Session, OptionsAreChecked) {
  FakePort port;
  Nav350SessionOptions o;
  o.angle_offset_rad = 8.0;
  EXPECT_THROW(Nav350Session(port, o), nav_world::ConfigError);
  o = {};
  o.max_timeouts = 0;
  EXPECT_THROW(Nav350Session(port, o), nav_world::ConfigError);
}

}  // namespace
}  // namespace nav_drivers
