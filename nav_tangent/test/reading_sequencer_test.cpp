#include "nav_tangent/reading_sequencer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nav_tangent {
namespace {

constexpr int kLaser = 0, kSonar = 1;

ReadingSequencer::Input scan(double stamp) {
  LaserScanInput in;
  in.stamp_s = stamp;
  return in;
}

ReadingSequencer::Input echo(double stamp, double range = 1.0) {
  SonarInput in;
  in.stamp_s = stamp;
  in.range_m = range;
  return in;
}

// What came out, as "L<stamp>" / "S<stamp>:<range>" in order.
std::vector<std::string> names(const std::vector<ReadingSequencer::Input>& out) {
  std::vector<std::string> n;
  for (const auto& r : out) {
    if (const auto* l = std::get_if<LaserScanInput>(&r)) {
      n.push_back("L" + std::to_string(l->stamp_s).substr(0, 5));
    } else {
      const auto& s = std::get<SonarInput>(r);
      n.push_back("S" + std::to_string(s.stamp_s).substr(0, 5) + ":" +
                  std::to_string(s.range_m).substr(0, 3));
    }
  }
  return n;
}

void append(std::vector<ReadingSequencer::Input>* all, std::vector<ReadingSequencer::Input> more) {
  for (auto& r : more) all->push_back(std::move(r));
}

TEST(ReadingSequencer, ReadingsOfTheSameInstantComeOutInStreamOrderWhicheverArrivedFirst) {
  for (const bool sonar_first : {false, true}) {
    ReadingSequencer seq(2, 0.02);
    std::vector<ReadingSequencer::Input> out;
    // Both streams have been level at 0.9.
    append(&out, seq.add(kLaser, scan(0.9)));
    append(&out, seq.add(kSonar, echo(0.9)));
    if (sonar_first) {
      append(&out, seq.add(kSonar, echo(1.0, 1.5)));
      append(&out, seq.add(kSonar, echo(1.0, 2.5)));
      EXPECT_EQ(seq.pending(), 2u);  // the laser is behind: held
      append(&out, seq.add(kLaser, scan(1.0)));
    } else {
      append(&out, seq.add(kLaser, scan(1.0)));
      EXPECT_EQ(seq.pending(), 1u);  // the sonar is behind: held
      append(&out, seq.add(kSonar, echo(1.0, 1.5)));
      append(&out, seq.add(kSonar, echo(1.0, 2.5)));
    }
    EXPECT_EQ(names(out), (std::vector<std::string>{"L0.900", "S0.900:1.0", "L1.000", "S1.000:1.5",
                                                    "S1.000:2.5"}))
        << "sonar first: " << sonar_first;
    EXPECT_EQ(seq.pending(), 0u);
    EXPECT_EQ(seq.late(), 0);
  }
}

TEST(ReadingSequencer, AStreamThatIsBehindHoldsTheOtherAtMostTheWindow) {
  ReadingSequencer seq(2, 0.02);
  seq.add(kSonar, echo(1.0));
  EXPECT_TRUE(seq.add(kLaser, scan(1.0)).size() == 2);
  // The sonar sweeps at 10 Hz: the laser's 75 Hz scans wait for it no longer than 20 ms.
  EXPECT_TRUE(seq.add(kLaser, scan(1.013)).empty());
  EXPECT_TRUE(seq.add(kLaser, scan(1.026)).empty());
  EXPECT_EQ(names(seq.add(kLaser, scan(1.040))), (std::vector<std::string>{"L1.013"}));
  EXPECT_EQ(names(seq.add(kLaser, scan(1.053))), (std::vector<std::string>{"L1.026"}));
  EXPECT_EQ(seq.pending(), 2u);
  // The next sweep comes: what is older goes first, then the sweep, then the laser's.
  EXPECT_EQ(names(seq.add(kSonar, echo(1.05))), (std::vector<std::string>{"L1.040", "S1.050:1.0"}));
  EXPECT_EQ(seq.pending(), 1u);  // 1.053 waits for the sonar to pass it
  EXPECT_EQ(seq.late(), 0);
}

TEST(ReadingSequencer, WithOneStreamNothingWaits) {
  ReadingSequencer seq(1, 0.02);
  EXPECT_EQ(seq.add(kLaser, scan(1.0)).size(), 1u);
  EXPECT_EQ(seq.add(kLaser, scan(1.013)).size(), 1u);
  EXPECT_EQ(seq.pending(), 0u);
}

TEST(ReadingSequencer, AReadingOlderThanOneHandedOnGoesOnAtOnceAndIsCounted) {
  ReadingSequencer seq(2, 0.02);
  seq.add(kLaser, scan(1.0));
  seq.add(kSonar, echo(1.0));
  seq.add(kLaser, scan(1.05));  // the sonar silent: 1.05 held, nothing newer yet
  EXPECT_EQ(names(seq.add(kLaser, scan(1.08))), (std::vector<std::string>{"L1.050"}));
  const auto out = seq.add(kSonar, echo(1.02));  // 30 ms late, behind 1.05 already gone
  EXPECT_EQ(names(out), (std::vector<std::string>{"S1.020:1.0"}));
  EXPECT_EQ(seq.late(), 1);
}

TEST(ReadingSequencer, ANonFiniteStampGoesOnAtOnceAndChangesNothing) {
  ReadingSequencer seq(2, 0.02);
  seq.add(kLaser, scan(1.0));
  EXPECT_EQ(seq.add(kSonar, echo(std::numeric_limits<double>::quiet_NaN())).size(), 1u);
  EXPECT_EQ(seq.add(kSonar, echo(std::numeric_limits<double>::infinity())).size(), 1u);
  EXPECT_EQ(seq.pending(), 1u);  // the laser's 1.0 still waits for the sonar
  EXPECT_EQ(seq.add(kSonar, echo(1.0)).size(), 2u);
  EXPECT_EQ(seq.late(), 0);
}

TEST(ReadingSequencer, RefusesBadArguments) {
  EXPECT_THROW(ReadingSequencer(0, 0.02), std::invalid_argument);
  EXPECT_THROW(ReadingSequencer(2, -0.01), std::invalid_argument);
  EXPECT_THROW(ReadingSequencer(2, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
  ReadingSequencer seq(2, 0.02);
  EXPECT_THROW(seq.add(2, scan(1.0)), std::out_of_range);
  EXPECT_THROW(seq.add(-1, scan(1.0)), std::out_of_range);
}

// The property the detector needs: two streams, each in its own order, interleaved at
// random with up to a window of skew between them, always come out in the same order:
// by stamp, ties in stream order.
TEST(ReadingSequencer, EveryInterleavingWithinTheWindowGivesTheSameOrder) {
  std::vector<std::pair<int, double>> laser, sonar;
  for (int i = 0; i < 300; ++i)
    laser.emplace_back(kLaser, 0.04 * std::floor(i / 3.0) + 0.01 * (i % 3));
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 8; ++k) sonar.emplace_back(kSonar, 0.1 * i);  // a sweep of 8 at once
  std::vector<std::string> first;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    ReadingSequencer seq(2, 0.05);
    std::vector<ReadingSequencer::Input> out;
    size_t a = 0, b = 0;
    while (a < laser.size() || b < sonar.size()) {
      // Either stream next, as long as neither gets more than 45 ms ahead of the other.
      const bool can_a =
          a < laser.size() && (b >= sonar.size() || laser[a].second <= sonar[b].second + 0.045);
      const bool can_b =
          b < sonar.size() && (a >= laser.size() || sonar[b].second <= laser[a].second + 0.045);
      ASSERT_TRUE(can_a || can_b);
      if (can_a && (!can_b || rng() % 2 == 0)) {
        append(&out, seq.add(kLaser, scan(laser[a++].second)));
      } else {
        append(&out,
               seq.add(kSonar, echo(sonar[b].second, 1.0 + 0.1 * static_cast<double>(b % 8))));
        ++b;
      }
    }
    EXPECT_EQ(seq.late(), 0);
    auto n = names(out);
    if (trial == 0) {
      first = n;
      // Sorted by stamp, the laser first among equals.
      for (size_t i = 1; i < out.size(); ++i) {
        const double s0 = std::visit([](const auto& r) { return r.stamp_s; }, out[i - 1]);
        const double s1 = std::visit([](const auto& r) { return r.stamp_s; }, out[i]);
        ASSERT_LE(s0, s1) << i;
      }
    } else {
      ASSERT_EQ(n, first) << "trial " << trial;
    }
  }
  EXPECT_GT(first.size(), 500u);  // all but the last readings held for a stream behind
}

}  // namespace
}  // namespace nav_tangent
