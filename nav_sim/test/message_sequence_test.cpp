#include "nav_sim/message_sequence.h"

#include <gtest/gtest.h>

namespace nav_sim {
namespace {

using Seen = MessageSequence::Seen;

TEST(MessageSequenceTest, EveryMessageFromTheFirstIsNothingLost) {
  MessageSequence s;
  for (uint32_t seq = 0; seq < 5; ++seq) EXPECT_EQ(s.onMessage(seq), Seen::kNext) << seq;
  EXPECT_EQ(s.lost(), 0);
}

TEST(MessageSequenceTest, ALateConnectionHasLostTheFirstMessages) {
  // The failure it is there for: the monitor connected after the planner's first 4 plans.
  MessageSequence s;
  EXPECT_EQ(s.onMessage(4), Seen::kAfterGap);
  EXPECT_EQ(s.missed(), 4u);
  EXPECT_EQ(s.onMessage(5), Seen::kNext);
  EXPECT_EQ(s.missed(), 0u);
  EXPECT_EQ(s.lost(), 4);
}

TEST(MessageSequenceTest, GapsAddUp) {
  MessageSequence s;
  s.onMessage(0);
  EXPECT_EQ(s.onMessage(2), Seen::kAfterGap);
  EXPECT_EQ(s.onMessage(6), Seen::kAfterGap);
  EXPECT_EQ(s.missed(), 3u);
  EXPECT_EQ(s.lost(), 4);
}

TEST(MessageSequenceTest, TheLatchedMessageAgainIsNotNew) {
  MessageSequence s;
  s.onMessage(0);
  s.onMessage(1);
  EXPECT_EQ(s.onMessage(1), Seen::kRepeated);
  EXPECT_EQ(s.onMessage(2), Seen::kNext);
  EXPECT_EQ(s.lost(), 0);
}

TEST(MessageSequenceTest, ARestartedPublisherCountsFromZeroAgain) {
  MessageSequence s;
  for (uint32_t seq = 0; seq < 4; ++seq) s.onMessage(seq);
  EXPECT_EQ(s.onMessage(0), Seen::kRestarted);
  EXPECT_EQ(s.missed(), 0u);
  EXPECT_EQ(s.onMessage(1), Seen::kNext);
  EXPECT_EQ(s.onMessage(1), Seen::kRepeated);
  // Restarted, and its first message lost as well.
  for (uint32_t seq = 2; seq < 6; ++seq) s.onMessage(seq);
  EXPECT_EQ(s.onMessage(1), Seen::kRestarted);
  EXPECT_EQ(s.missed(), 1u);
  EXPECT_EQ(s.lost(), 1);
}

}  // namespace
}  // namespace nav_sim
