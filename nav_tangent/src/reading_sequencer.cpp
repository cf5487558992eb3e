#include "nav_tangent/reading_sequencer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace nav_tangent {
namespace {
constexpr double kNever = -std::numeric_limits<double>::infinity();

double stampOf(const ReadingSequencer::Input& input) {
  return std::visit([](const auto& in) { return in.stamp_s; }, input);
}
}  // namespace

ReadingSequencer::ReadingSequencer(int stream_count, double window_s)
    : window_s_(window_s), newest_(kNever), released_(kNever) {
  if (stream_count < 1)
    throw std::invalid_argument("ReadingSequencer: stream_count must be >= 1, got " +
                                std::to_string(stream_count));
  if (!(window_s >= 0.0) || !std::isfinite(window_s))
    throw std::invalid_argument("ReadingSequencer: window_s must be finite and >= 0, got " +
                                std::to_string(window_s));
  latest_.assign(static_cast<std::size_t>(stream_count), kNever);
}

std::vector<ReadingSequencer::Input> ReadingSequencer::add(int stream, Input input) {
  if (stream < 0 || static_cast<std::size_t>(stream) >= latest_.size())
    throw std::out_of_range("ReadingSequencer: no stream " + std::to_string(stream));
  const double stamp = stampOf(input);
  std::vector<Input> due;
  if (!std::isfinite(stamp)) {
    due.push_back(std::move(input));
    return due;
  }
  auto& latest = latest_[static_cast<std::size_t>(stream)];
  latest = std::max(latest, stamp);
  newest_ = std::max(newest_, stamp);
  if (stamp < released_) {  // its turn is past: on at once, out of order
    ++late_;
    due.push_back(std::move(input));
    return due;
  }
  held_.emplace(Key{stamp, stream, arrivals_++}, std::move(input));

  // Due: every stream has come up to it, or a reading window_s newer has come.
  const double level = *std::min_element(latest_.begin(), latest_.end());
  const double horizon = std::max(level, newest_ - window_s_);
  while (!held_.empty() && std::get<0>(held_.begin()->first) <= horizon) {
    released_ = std::get<0>(held_.begin()->first);
    due.push_back(std::move(held_.begin()->second));
    held_.erase(held_.begin());
  }
  return due;
}

}  // namespace nav_tangent
