#include "nav_sim/wheel_history.h"

#include <algorithm>

namespace nav_sim {

void WheelHistory::add(double wall_s, double left_mps, double right_mps) {
  if (!samples_.empty()) wall_s = std::max(wall_s, samples_.back().wall_s);
  samples_.push_back({wall_s, left_mps, right_mps});
  if (samples_.size() > kMaxSamples) samples_.pop_front();
}

WheelHistory::Speeds WheelHistory::at(double wall_s) {
  Speeds out;
  if (samples_.empty()) return out;
  // Keep the newest sample measured by wall_s and the one before it.
  while (samples_.size() > 2 && samples_[2].wall_s <= wall_s) samples_.pop_front();
  // [a, b]: the newest measured by wall_s and the next one (interpolation), or the two
  // newest measured by then (extrapolation).
  size_t a = 0;
  if (samples_.size() >= 2 && samples_[1].wall_s <= wall_s) a = samples_.size() > 2 ? 1 : 0;
  const Sample& s = samples_[a];
  if (a + 1 >= samples_.size() || wall_s < s.wall_s) {
    // One sample, or none measured yet by wall_s: the oldest (newest) held.
    const Sample& held = wall_s < s.wall_s ? samples_.front() : samples_.back();
    out.left_mps = held.left;
    out.right_mps = held.right;
    return out;
  }
  const Sample& e = samples_[a + 1];
  const double span = e.wall_s - s.wall_s;
  if (!(span > 1e-6) || span > kMaxGapS) {
    const Sample& held = e.wall_s <= wall_s ? e : s;
    out.left_mps = held.left;
    out.right_mps = held.right;
    return out;
  }
  const double f = std::min((wall_s - s.wall_s) / span, 2.0);
  out.left_mps = s.left + f * (e.left - s.left);
  out.right_mps = s.right + f * (e.right - s.right);
  return out;
}

}  // namespace nav_sim
