// Recording files for the emulators: parsing, every kind of bad line, playback timing.
#include "nav_drivers/recording.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace nav_drivers::recording {
namespace {

std::string scanLine(double t, int n, const std::string& range) {
  std::string s = std::to_string(t);
  for (int i = 0; i < n; ++i) s += "," + range;
  return s + "\n";
}

TEST(Recording, ParsesNav200Lines) {
  const auto r = parseNav200(
      "# t, x, y, heading, quality, reflectors\n"
      "10.0, 1.5, 2.25, -0.5, 90, 6\n"
      "\n"
      "10.125,1.51,2.26,-0.49,254,2\r\n",
      "rec");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0].t_s, 10.0);
  EXPECT_DOUBLE_EQ(r[0].y_m, 2.25);
  EXPECT_DOUBLE_EQ(r[0].heading_rad, -0.5);
  EXPECT_EQ(r[0].quality, 90);
  EXPECT_EQ(r[1].quality, 254);
  EXPECT_EQ(r[1].reflectors, 2);
}

TEST(Recording, RefusesBadNav200Lines) {
  const auto fails = [](const std::string& text, const std::string& says) {
    try {
      parseNav200(text, "rec");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const RecordingError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails("1,2,3\n", "rec:1: want 6 fields");
  fails("0,1,1,0,90,6\n0,1,1,0,90,6\n", "rec:2: time does not increase");
  fails("0,1,nan,0,90,6\n", "y_m 'nan' is not a finite number");
  fails("0,1,1,0,101,6\n", "quality must be 0 .. 100");
  fails("0,1,1,0,90,6.5\n", "reflectors '6.5' is not a whole number");
  fails("0,1x,1,0,90,6\n", "x_m '1x'");
  fails("# nothing\n", "rec: no records");
  EXPECT_THROW(loadNav200("/nonexistent/file"), RecordingError);
}

TEST(Recording, ParsesLmsLinesWithInfinity) {
  const auto r = parseLms(scanLine(0.0, 181, "2.5") + scanLine(0.0133, 181, "inf"), "scan");
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].ranges_m.size(), 181u);
  EXPECT_DOUBLE_EQ(r[0].ranges_m[90], 2.5);
  EXPECT_TRUE(std::isinf(r[1].ranges_m[0]));
}

TEST(Recording, RefusesBadLmsLines) {
  EXPECT_THROW(parseLms(scanLine(0, 180, "1"), "s"), RecordingError);
  EXPECT_THROW(parseLms(scanLine(0, 181, "1") + scanLine(1, 361, "1"), "s"), RecordingError);
  EXPECT_THROW(parseLms(scanLine(0, 181, "-1"), "s"), RecordingError);
  EXPECT_THROW(parseLms(scanLine(0, 181, "nan"), "s"), RecordingError);
}

TEST(Playback, GivesTheLastDueRecord) {
  const Playback p({5.0, 5.1, 5.3}, false);
  EXPECT_EQ(p.due(-0.01), -1);
  EXPECT_EQ(p.due(0.0), 0);
  EXPECT_EQ(p.due(0.099), 0);
  EXPECT_EQ(p.due(0.1), 1);
  EXPECT_EQ(p.due(0.31), 2);
  EXPECT_TRUE(p.running(0.44));  // the last record, for one mean spacing (0.15 s)
  EXPECT_FALSE(p.running(0.46));
  EXPECT_NEAR(p.duration(), 0.3, 1e-12);
}

TEST(Playback, LoopsAfterOneMeanSpacing) {
  const Playback p({0.0, 0.1, 0.2}, true);  // period 0.3 s
  EXPECT_EQ(p.due(0.25), 2);
  EXPECT_EQ(p.due(0.31), 0);
  EXPECT_EQ(p.due(0.41), 1);
  EXPECT_TRUE(p.running(100.0));
}

}  // namespace
}  // namespace nav_drivers::recording
