// Messages lost between one publisher and a subscriber, by their header.seq (ROS-free).
//
// roscpp numbers each publisher's messages from 0 (header.seq, written as it serializes
// one: the same numbers to every subscriber in another process; a nodelet in the same
// manager gets the message as it was published), so a subscriber that must see all of them (the
// scenario monitor on the latched /plan: each plan is a replan, and the first one times the run)
// can tell that it did not. A latched message is delivered again when a connection is made again; a
// publisher that restarts numbers from 0 again.
#pragma once

#include <cstdint>
#include <optional>

namespace nav_sim {

class MessageSequence {
 public:
  enum class Seen {
    kNext,       ///< the one due (the first one: seq 0)
    kAfterGap,   ///< new, with missed() messages lost before it
    kRepeated,   ///< the newest again (a latched message on a new connection): not new
    kRestarted,  ///< older than the newest: a new publisher, from its missed() first
  };

  /// Takes the next message's seq.
  Seen onMessage(uint32_t seq);
  /// How many were lost before the last message (kAfterGap, kRestarted).
  uint32_t missed() const { return missed_; }
  /// How many were lost over all.
  long lost() const { return lost_; }

 private:
  std::optional<uint32_t> next_;
  uint32_t missed_ = 0;
  long lost_ = 0;
};

}  // namespace nav_sim
