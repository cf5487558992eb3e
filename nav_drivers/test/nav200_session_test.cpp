// Nav200Session against a fake NAV200 on a fake port: the setup sequence, the position
// requests with the speed, quality to sigma, the refusals and flags that are not a fix,
// garbage on the line, and the timeouts that close the port.
#include "nav_drivers/nav200_session.h"

#include <gtest/gtest.h>
#include <nav_world/common.h>

#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "fake_port.h"

namespace nav_drivers {
namespace {

using testing::FakePort;
using Bytes = FakePort::Bytes;

/// A NAV200 that answers the setup in kind and position requests with `position`.
struct FakeNav200 {
  nav200::Position position{1.25, -0.5, 0.3, 100, 6};
  std::vector<nav200::Telegram> requests;
  bool silent = false;           ///< answers nothing
  bool refuse_download = false;  ///< an error telegram for 'D','R'
  bool refuse_position = false;  ///< an error telegram for 'P','P' and 'P','v'
  Bytes garbage;                 ///< sent before every reply
  nav200::Parser parser;

  Bytes operator()(const Bytes& bytes) {
    Bytes out;
    for (auto& t : parser.feed(bytes.data(), bytes.size())) {
      requests.push_back(t);
      if (silent) continue;
      nav200::Telegram reply{t.mode, t.function, {}};
      if (t.mode == 'P' && (t.function == 'P' || t.function == 'v') && refuse_position) {
        reply = nav200::errorReply('P', {t.function, 4, 7, 4});
      } else if (t.mode == 'P' && (t.function == 'P' || t.function == 'v')) {
        reply = nav200::positionReply(position);
      } else if (t.mode == 'D' && t.function == 'R' && refuse_download) {
        reply = nav200::errorReply('D', {'R', 1, 4, 5});
      }
      out.insert(out.end(), garbage.begin(), garbage.end());
      const auto b = nav200::encode(reply);
      out.insert(out.end(), b.begin(), b.end());
    }
    return out;
  }
};

struct Fixture {
  FakePort port;
  FakeNav200 device;
  std::vector<std::string> warnings;
  Nav200SessionOptions options;

  Fixture() {
    options.reply_timeout_s = 0.05;
    options.reflectors = {{0, 1.5, -0.25}, {1, 4.0, 3.0}};
  }
  Nav200Session make() {
    port.device = [this](const Bytes& b) { return device(b); };
    return {port, options, [this](const std::string& tag, const std::string& text) {
              warnings.push_back(tag + ": " + text);
            }};
  }
};

std::string modes(const std::vector<nav200::Telegram>& ts) {
  std::string out;
  for (const auto& t : ts) out += std::string{t.mode, t.function, ' '};
  return out;
}

TEST(Nav200Session, ConnectRunsStandbyTheReflectorTableAndPositioningMode) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  EXPECT_TRUE(s.connected());
  EXPECT_EQ(modes(f.device.requests), "SA DA DR DR PA ");
  // The second reflector: layer 0, number 1, 4000 mm, 3000 mm (little-endian int32).
  const auto& dr = f.device.requests[3].data;
  ASSERT_EQ(dr.size(), 10U);
  EXPECT_EQ(dr[1], 1);
  EXPECT_EQ(dr[2] | (dr[3] << 8), 4000);
  EXPECT_EQ(dr[6] | (dr[7] << 8), 3000);
}

TEST(Nav200Session, NoReflectorTableMeansNoDownloadMode) {
  Fixture f;
  f.options.reflectors.clear();
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  EXPECT_EQ(modes(f.device.requests), "SA PA ");
}

TEST(Nav200Session, ASilentDeviceFailsTheSetupAfterThreeTriesAndClosesThePort) {
  Fixture f;
  f.device.silent = true;
  auto s = f.make();
  EXPECT_FALSE(s.connect());
  EXPECT_FALSE(s.connected());
  EXPECT_FALSE(f.port.isOpen());
  EXPECT_EQ(modes(f.device.requests), "SA SA SA ");
  EXPECT_EQ(s.counts().at("NAV200_RECONNECT"), 1);
  ASSERT_FALSE(f.warnings.empty());
  EXPECT_EQ(f.warnings.back(), "NAV200_INIT: no answer to standby");
}

TEST(Nav200Session, AnErrorTelegramInTheSetupIsNamedInWords) {
  Fixture f;
  f.device.refuse_download = true;
  auto s = f.make();
  EXPECT_FALSE(s.connect());
  EXPECT_EQ(s.counts().at("NAV200_DEVICE_ERROR"), 3);
  ASSERT_GE(f.warnings.size(), 2U);
  EXPECT_EQ(f.warnings[0],
            "NAV200_DEVICE_ERROR: download mode: wrong reflector number (class: user software, "
            "after 'R')");
  EXPECT_EQ(f.warnings.back(), "NAV200_INIT: no answer to reflector");
}

TEST(Nav200Session, AMissingPortIsCountedAndWarned) {
  Fixture f;
  f.port.refuse_open = true;
  auto s = f.make();
  EXPECT_FALSE(s.connect());
  EXPECT_EQ(s.counts().at("NAV200_RECONNECT"), 1);
  ASSERT_EQ(f.warnings.size(), 1U);
  EXPECT_EQ(f.warnings[0], "NAV200_PORT: /dev/fake: No such file or directory");
}

TEST(Nav200Session, AFixCarriesThePoseAndSigmasScaledByQuality) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  auto fix = s.requestPosition(0.0);
  ASSERT_TRUE(fix.has_value());
  EXPECT_DOUBLE_EQ(fix->x_m, 1.25);
  EXPECT_DOUBLE_EQ(fix->y_m, -0.5);
  EXPECT_NEAR(fix->heading_rad, 0.3, 1e-4);  // 32768 counts per pi
  EXPECT_DOUBLE_EQ(fix->sigma_m, 0.005);
  EXPECT_DOUBLE_EQ(fix->sigma_rad, 0.002);
  f.device.position.quality = 50;
  fix = s.requestPosition(0.0);
  ASSERT_TRUE(fix.has_value());
  EXPECT_DOUBLE_EQ(fix->sigma_m, 0.010);
  EXPECT_DOUBLE_EQ(fix->sigma_rad, 0.004);
}

TEST(Nav200Session, TheSpeedIsSentAlongTheLastFixsHeading) {
  Fixture f;
  f.device.position.heading_rad = nav_world::kPi / 2;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.requestPosition(0.4).has_value());  // heading still 0: vx = 400 mm/s
  ASSERT_TRUE(s.requestPosition(0.4).has_value());  // heading pi/2: vy = 400 mm/s
  const auto& first = f.device.requests[f.device.requests.size() - 2];
  const auto& second = f.device.requests.back();
  ASSERT_EQ(first.function, 'v');
  auto i16 = [](const std::vector<uint8_t>& d, size_t at) {
    return static_cast<int16_t>(d[at] | (d[at + 1] << 8));
  };
  EXPECT_EQ(i16(first.data, 0), 400);
  EXPECT_EQ(i16(first.data, 2), 0);
  EXPECT_EQ(i16(second.data, 0), 0);
  EXPECT_EQ(i16(second.data, 2), 400);
}

TEST(Nav200Session, WithoutSpeedThePlainPositionRequestIsSent) {
  Fixture f;
  f.options.use_speed = false;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.requestPosition(0.4).has_value());
  EXPECT_EQ(f.device.requests.back().function, 'P');
}

TEST(Nav200Session, FlagsFewReflectorsAndLowQualityAreNotAFix) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.device.position.quality = nav200::kQualityNoPosition;
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  f.device.position.quality = 80;
  f.device.position.reflectors = 2;
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  f.device.position.reflectors = 5;
  f.device.position.quality = 29;  // min_quality 30
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  f.device.position.quality = 30;
  EXPECT_TRUE(s.requestPosition(0.0).has_value());
  const auto c = s.counts();
  EXPECT_EQ(c.at("NAV200_INVALID"), 1);
  EXPECT_EQ(c.at("NAV200_LOW_QUALITY"), 2);
  EXPECT_EQ(f.warnings.back(),
            "NAV200_LOW_QUALITY: quality 29 (min 30), 5 reflectors: not published");
}

TEST(Nav200Session, GarbageAndRepliesInPiecesAreReadThrough) {
  Fixture f;
  f.device.garbage = {0x55, 0x02, 0x03, 0xAA, 0x02};
  f.port.piece = 3;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  const auto fix = s.requestPosition(0.0);
  ASSERT_TRUE(fix.has_value());
  EXPECT_DOUBLE_EQ(fix->x_m, 1.25);
  EXPECT_GT(s.counts().at("NAV200_SKIPPED_BYTES"), 0);
}

TEST(Nav200Session, FiveUnansweredRequestsCloseThePortAndTheCountsSurviveReconnecting) {
  Fixture f;
  f.device.garbage = {0x55};
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  ASSERT_TRUE(s.requestPosition(0.0).has_value());
  const long skipped = s.counts().at("NAV200_SKIPPED_BYTES");
  f.device.silent = true;
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(s.requestPosition(0.0).has_value());
    EXPECT_TRUE(s.connected()) << i;
  }
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  EXPECT_FALSE(s.connected());
  EXPECT_FALSE(f.port.isOpen());
  EXPECT_EQ(s.counts().at("NAV200_TIMEOUT"), 5);
  EXPECT_EQ(f.warnings.back(),
            "NAV200_TIMEOUT: 5 requests in a row unanswered or refused: reconnecting");
  f.device.silent = false;
  ASSERT_TRUE(s.connect());
  EXPECT_EQ(f.port.opens, 2);
  EXPECT_GE(s.counts().at("NAV200_SKIPPED_BYTES"), skipped);  // the old parser's count kept
}

TEST(Nav200Session, AVanishedPortIsNotConnected) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.port.vanish();
  EXPECT_FALSE(s.connected());
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  ASSERT_TRUE(s.connect());
  EXPECT_TRUE(s.requestPosition(0.0).has_value());
}

TEST(Nav200Session, StopEndsTheWaitAtOnce) {
  Fixture f;
  f.options.reply_timeout_s = 10.0;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.device.silent = true;
  // stop() from another thread while the request waits: the wait ends then, not after
  // the 10 s reply timeout (the bound below is half of that, far from the 20 ms slice).
  std::thread stopper([&s] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.stop();
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(s.requestPosition(0.0).has_value());
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stopper.join();
  EXPECT_LT(waited, 5.0);
}

TEST(Nav200Session, ErrorTelegramsAreNoAnswerForTheReconnect) {
  Fixture f;
  auto s = f.make();
  ASSERT_TRUE(s.connect());
  f.device.position.quality = 100;
  f.device.refuse_position = true;
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(s.requestPosition(0.0).has_value());
  EXPECT_FALSE(s.connected());  // five error telegrams in a row: reconnect
  EXPECT_EQ(s.counts().at("NAV200_DEVICE_ERROR"), 5);
  EXPECT_EQ(s.counts().count("NAV200_TIMEOUT"), 0U);  // refused, not timed out
}

TEST(Nav200Session, OptionsAreChecked) {
  FakePort port;
  Nav200SessionOptions o;
  o.min_quality = 101;
  EXPECT_THROW(Nav200Session(port, o), nav_world::ConfigError);
  o = {};
  o.pose_sigma_m = 0.0;
  EXPECT_THROW(Nav200Session(port, o), nav_world::ConfigError);
  o = {};
  o.reflectors = {{0, std::nan(""), 0.0}};
  EXPECT_THROW(Nav200Session(port, o), nav_world::ConfigError);
}

}  // namespace
}  // namespace nav_drivers
