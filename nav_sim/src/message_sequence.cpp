#include "nav_sim/message_sequence.h"

namespace nav_sim {

MessageSequence::Seen MessageSequence::onMessage(uint32_t seq) {
  const uint32_t due = next_.value_or(0);
  missed_ = 0;
  Seen seen = Seen::kNext;
  if (next_ && seq + 1 == due) {
    return Seen::kRepeated;
  } else if (seq > due) {
    missed_ = seq - due;
    seen = Seen::kAfterGap;
  } else if (seq < due) {
    missed_ = seq;  // the new publisher's messages before this one
    seen = Seen::kRestarted;
  }
  lost_ += missed_;
  next_ = seq + 1;
  return seen;
}

}  // namespace nav_sim
