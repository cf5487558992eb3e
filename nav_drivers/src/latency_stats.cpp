#include "nav_drivers/latency_stats.h"

#include <algorithm>
#include <cmath>

namespace nav_drivers {

LatencyStats::LatencyStats(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {
  samples_.reserve(capacity_);
}

void LatencyStats::add(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return;
  ++total_;
  if (samples_.size() < capacity_) {
    samples_.push_back(seconds);
    return;
  }
  samples_[next_] = seconds;
  next_ = (next_ + 1) % capacity_;
}

double LatencyStats::percentile(double q) const {
  if (samples_.empty()) return 0.0;
  std::vector<double> sorted = samples_;
  const double clamped = std::clamp(q, 0.0, 1.0);
  // Nearest rank: the smallest sample with at least q of the samples at or below it.
  const auto rank = static_cast<size_t>(std::ceil(clamped * static_cast<double>(sorted.size())));
  const size_t index = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(index), sorted.end());
  return sorted[index];
}

}  // namespace nav_drivers
