#include "nav_tangent/reading_sequencer.h"

#include <gtest/gtest.h>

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

// A reading as the test sees it: which stream, its stamp, and a label.
struct Reading {
  int stream = 0;
  double stamp_s = 0.0;
  std::string label;
};
using Sequencer = ReadingSequencer<Reading>;

std::vector<Reading> add(Sequencer* seq, int stream, double stamp, const std::string& label = "") {
  return seq->add(stream, stamp, Reading{stream, stamp, label});
}

// What came out, as "L<stamp>" / "S<stamp><label>" in order.
std::vector<std::string> names(const std::vector<Reading>& out) {
  std::vector<std::string> n;
  n.reserve(out.size());
  for (const auto& r : out)
    n.push_back((r.stream == kLaser ? "L" : "S") + std::to_string(r.stamp_s).substr(0, 5) +
                r.label);
  return n;
}

void append(std::vector<Reading>* all, const std::vector<Reading>& more) {
  all->insert(all->end(), more.begin(), more.end());
}

using Names = std::vector<std::string>;

TEST(ReadingSequencer, ReadingsOfTheSameInstantComeOutInStreamOrderWhicheverArrivedFirst) {
  for (const bool sonar_first : {false, true}) {
    Sequencer seq(2, 0.02);
    std::vector<Reading> out;
    append(&out, add(&seq, kLaser, 0.9));  // both streams level at 0.9
    append(&out, add(&seq, kSonar, 0.9));
    if (sonar_first) {
      append(&out, add(&seq, kSonar, 1.0, "a"));
      append(&out, add(&seq, kSonar, 1.0, "b"));
      EXPECT_EQ(seq.pending(), 2u);  // the laser is behind: held
      append(&out, add(&seq, kLaser, 1.0));
    } else {
      append(&out, add(&seq, kLaser, 1.0));
      EXPECT_EQ(seq.pending(), 1u);  // the sonar is behind: held
      append(&out, add(&seq, kSonar, 1.0, "a"));
      append(&out, add(&seq, kSonar, 1.0, "b"));
    }
    EXPECT_EQ(names(out), (Names{"L0.900", "S0.900", "L1.000", "S1.000a", "S1.000b"}))
        << "sonar first: " << sonar_first;
    EXPECT_EQ(seq.pending(), 0u);
    EXPECT_EQ(seq.late(), 0);
  }
}

TEST(ReadingSequencer, AStreamThatIsBehindHoldsTheOtherUntilAReadingAWindowNewer) {
  Sequencer seq(2, 0.02);
  add(&seq, kSonar, 1.0);
  EXPECT_EQ(add(&seq, kLaser, 1.0).size(), 2u);
  // The sonar sweeps at 10 Hz: each of the laser's scans waits for one 20 ms newer.
  EXPECT_TRUE(add(&seq, kLaser, 1.0125).empty());
  EXPECT_TRUE(add(&seq, kLaser, 1.025).empty());
  EXPECT_EQ(names(add(&seq, kLaser, 1.033)), (Names{"L1.012"}));
  EXPECT_EQ(names(add(&seq, kLaser, 1.046)), (Names{"L1.025"}));
  EXPECT_EQ(seq.pending(), 2u);
  // The next sweep comes: what is older goes first, then the sweep.
  EXPECT_EQ(names(add(&seq, kSonar, 1.04)), (Names{"L1.033", "S1.040"}));
  EXPECT_EQ(seq.pending(), 1u);  // 1.046 waits for the sonar to pass it
  EXPECT_EQ(seq.late(), 0);
}

TEST(ReadingSequencer, AReadingExactlyAWindowNewerIsEnough) {
  Sequencer seq(2, 0.25);  // binary fractions: no rounding at the threshold
  add(&seq, kSonar, 0.5);
  EXPECT_EQ(names(add(&seq, kLaser, 1.0)), (Names{"S0.500"}));  // level: the sonar's goes
  EXPECT_TRUE(add(&seq, kLaser, 1.125).empty());
  EXPECT_EQ(names(add(&seq, kLaser, 1.25)), (Names{"L1.000"}));
}

TEST(ReadingSequencer, WithOneStreamNothingWaits) {
  Sequencer seq(1, 0.02);
  EXPECT_EQ(add(&seq, kLaser, 1.0).size(), 1u);
  EXPECT_EQ(add(&seq, kLaser, 1.013).size(), 1u);
  EXPECT_EQ(seq.pending(), 0u);
}

TEST(ReadingSequencer, WithAZeroWindowItIsArrivalOrder) {
  Sequencer seq(2, 0.0);
  EXPECT_EQ(names(add(&seq, kSonar, 1.0)), (Names{"S1.000"}));
  EXPECT_EQ(names(add(&seq, kLaser, 1.0)), (Names{"L1.000"}));  // level with a later stream
  EXPECT_EQ(seq.late(), 1);
}

TEST(ReadingSequencer, AReadingAfterItsTurnGoesOnAtOnceAndIsCounted) {
  Sequencer seq(2, 0.02);
  add(&seq, kLaser, 1.0);
  add(&seq, kSonar, 1.0);
  add(&seq, kLaser, 1.05);  // the sonar silent: 1.05 held, nothing newer yet
  EXPECT_EQ(names(add(&seq, kLaser, 1.08)), (Names{"L1.050"}));
  EXPECT_EQ(names(add(&seq, kSonar, 1.02)), (Names{"S1.020"}));  // behind 1.05, gone
  EXPECT_EQ(seq.late(), 1);
  // Level in time with the last handed on but of an earlier stream: also after its turn
  // (ties go laser first).
  Sequencer tie(2, 0.02);
  add(&tie, kLaser, 0.9);
  add(&tie, kSonar, 1.0);
  add(&tie, kSonar, 1.03);  // hands on the sonar's 1.0, the laser silent
  EXPECT_EQ(names(add(&tie, kLaser, 1.0)), (Names{"L1.000"}));
  EXPECT_EQ(tie.late(), 1);
}

TEST(ReadingSequencer, AClockThatGoesBackStartsTheOrderAfresh) {
  Sequencer seq(2, 0.02);
  add(&seq, kLaser, 100.0);
  add(&seq, kSonar, 100.0);
  add(&seq, kLaser, 100.01);  // held for the sonar
  // The bag played again from its start: what was held goes on, then the order is new.
  EXPECT_EQ(names(add(&seq, kSonar, 0.5)), (Names{"L100.0"}));
  EXPECT_EQ(seq.restarts(), 1);
  EXPECT_EQ(seq.pending(), 1u);  // the sonar's 0.5 waits for the laser to come level
  EXPECT_EQ(names(add(&seq, kLaser, 0.5)), (Names{"L0.500", "S0.500"}));
  EXPECT_EQ(seq.late(), 0);
}

TEST(ReadingSequencer, ANonFiniteStampGoesOnAtOnceAndChangesNothing) {
  Sequencer seq(2, 0.02);
  add(&seq, kLaser, 1.0);
  EXPECT_EQ(add(&seq, kSonar, std::numeric_limits<double>::quiet_NaN()).size(), 1u);
  EXPECT_EQ(add(&seq, kSonar, std::numeric_limits<double>::infinity()).size(), 1u);
  EXPECT_EQ(seq.pending(), 1u);  // the laser's 1.0 still waits for the sonar
  EXPECT_EQ(add(&seq, kSonar, 1.0).size(), 2u);
  EXPECT_EQ(seq.late(), 0);
  EXPECT_EQ(seq.restarts(), 0);
}

TEST(ReadingSequencer, RefusesBadArguments) {
  EXPECT_THROW(Sequencer(0, 0.02), std::invalid_argument);
  EXPECT_THROW(Sequencer(2, -0.01), std::invalid_argument);
  EXPECT_THROW(Sequencer(2, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  Sequencer seq(2, 0.02);
  EXPECT_THROW(add(&seq, 2, 1.0), std::out_of_range);
  EXPECT_THROW(add(&seq, -1, 1.0), std::out_of_range);
}

// The property the detector needs, with the robot's rates and the shipped window: the
// laser at 75 Hz, the sonar's sweeps of 8 echoes at 10 Hz (some at a laser scan's very
// stamp), interleaved at random with the sonar up to 10 ms behind or ahead of the laser:
// always one order, by stamp, ties laser first.
TEST(ReadingSequencer, EveryInterleavingWithinTheWindowGivesTheSameOrder) {
  std::vector<Reading> laser, sonar;
  for (int i = 0; i < 300; ++i) laser.push_back({kLaser, i * 0.04 / 3.0, ""});
  for (int i = 0; i < 40; ++i)
    for (int k = 0; k < 8; ++k) sonar.push_back({kSonar, 0.1 * i, std::to_string(k)});
  Names first;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Sequencer seq(2, 0.02);
    std::vector<Reading> out;
    size_t a = 0, b = 0;
    while (a < laser.size() || b < sonar.size()) {
      // Either stream next, as long as neither gets more than 10 ms ahead of the other.
      const bool can_a =
          a < laser.size() && (b >= sonar.size() || laser[a].stamp_s <= sonar[b].stamp_s + 0.01);
      const bool can_b =
          b < sonar.size() && (a >= laser.size() || sonar[b].stamp_s <= laser[a].stamp_s + 0.01);
      ASSERT_TRUE(can_a || can_b);
      const Reading& r = (can_a && (!can_b || rng() % 2 == 0)) ? laser[a++] : sonar[b++];
      append(&out, seq.add(r.stream, r.stamp_s, r));
    }
    EXPECT_EQ(seq.late(), 0);
    const Names n = names(out);
    if (trial == 0) {
      first = n;
      for (size_t i = 1; i < out.size(); ++i) {
        ASSERT_LE(out[i - 1].stamp_s, out[i].stamp_s) << i;
        if (out[i - 1].stamp_s == out[i].stamp_s) {
          ASSERT_LE(out[i - 1].stream, out[i].stream) << i;  // the laser first
        }
      }
    } else {
      ASSERT_EQ(n, first) << "trial " << trial;
    }
  }
  // All but the last few, held for a stream that never comes level again.
  EXPECT_GE(first.size(), laser.size() + sonar.size() - 10);
}

}  // namespace
}  // namespace nav_tangent
