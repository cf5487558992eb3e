// The laser's scans and the sonar ring's echoes in the order of their stamps, before the
// obstacle detector sees them. ROS-free, header-only (the payload is the caller's: the
// ROS side keeps each reading's exact stamp and frame with it).
//
// Each sensor reaches the detector through its own subscription and tf filter, so the two
// streams arrive interleaved in whatever order the transport had that time, and the
// detector's tracks depend on that order (a cluster that starts or joins a track before
// or after an echo that counts as its miss). Measured on one recorded Fig. 9 run replayed
// three times: the poses bit-identical, the obstacles not (up to 1 mm apart, and live runs
// 0.6-8.1 mm from their replays). The sequencer holds a reading until every other stream
// has come up to its stamp or a reading window_s newer than it has come (the other stream
// late or silent), and hands the held readings on oldest first, ties in stream order,
// then in arrival order. Given the same readings within the window, the same order: a
// replay computes what the live node computed.
//
// Held readings leave only when another reading comes: a stream that is alone (the other
// silent) waits for its own next reading beyond the window, and what is held when every
// stream stops stays held. A reading that comes after its turn (older than, or level with
// a later stream than, the last one handed on) is handed on at once and counted in
// late(). A stamp more than kRestartS behind the last one handed on is a clock that went
// back (a bag played again, a simulator restarted): what is held is handed on, the order
// starts afresh from it, and restarts() counts it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace nav_tangent {

template <class Payload>
class ReadingSequencer {
 public:
  /// A stamp this far (s) behind the last one handed on restarts the order.
  static constexpr double kRestartS = 1.0;

  /// stream_count >= 1 streams (0 .. stream_count - 1); window_s >= 0 (0: nothing waits
  /// for a stream that is behind: arrival order). Throws std::invalid_argument.
  ReadingSequencer(int stream_count, double window_s) : window_s_(window_s) {
    if (stream_count < 1)
      throw std::invalid_argument("ReadingSequencer: stream_count must be >= 1, got " +
                                  std::to_string(stream_count));
    if (!(window_s >= 0.0) || !std::isfinite(window_s))
      throw std::invalid_argument("ReadingSequencer: window_s must be finite and >= 0, got " +
                                  std::to_string(window_s));
    latest_.assign(static_cast<std::size_t>(stream_count), kNever);
  }

  /// Queues a reading of `stream` stamped stamp_s and returns the readings now due, oldest
  /// first. A non-finite stamp is handed on at once and changes nothing (the detector
  /// refuses it and counts it). Throws std::out_of_range for a bad stream.
  std::vector<Payload> add(int stream, double stamp_s, Payload payload) {
    if (stream < 0 || static_cast<std::size_t>(stream) >= latest_.size())
      throw std::out_of_range("ReadingSequencer: no stream " + std::to_string(stream));
    std::vector<Payload> due;
    if (!std::isfinite(stamp_s)) {
      due.push_back(std::move(payload));
      return due;
    }
    if (stamp_s < std::get<0>(released_) - kRestartS) {  // the clock went back
      ++restarts_;
      for (auto& held : held_) due.push_back(std::move(held.second));
      held_.clear();
      latest_.assign(latest_.size(), kNever);
      newest_ = kNever;
      released_ = {kNever, -1};
    }
    auto& latest = latest_[static_cast<std::size_t>(stream)];
    latest = std::max(latest, stamp_s);
    newest_ = std::max(newest_, stamp_s);
    if (std::make_tuple(stamp_s, stream) < released_) {  // its turn is past
      ++late_;
      due.push_back(std::move(payload));
      return due;
    }
    held_.emplace(Key{stamp_s, stream, arrivals_++}, std::move(payload));

    // Due: every stream has come up to it, or a reading window_s newer has come.
    const double level = *std::min_element(latest_.begin(), latest_.end());
    const double horizon = std::max(level, newest_ - window_s_);
    while (!held_.empty() && std::get<0>(held_.begin()->first) <= horizon) {
      released_ = {std::get<0>(held_.begin()->first), std::get<1>(held_.begin()->first)};
      due.push_back(std::move(held_.begin()->second));
      held_.erase(held_.begin());
    }
    return due;
  }

  long late() const { return late_; }
  long restarts() const { return restarts_; }
  std::size_t pending() const { return held_.size(); }

 private:
  static constexpr double kNever = -std::numeric_limits<double>::infinity();
  using Key = std::tuple<double, int, std::uint64_t>;  // stamp, stream, arrival
  double window_s_;
  std::vector<double> latest_;  ///< per stream: the newest stamp seen (-inf before any)
  double newest_ = kNever;
  std::tuple<double, int> released_{kNever, -1};  ///< the last handed on: stamp, stream
  std::uint64_t arrivals_ = 0;
  long late_ = 0, restarts_ = 0;
  std::map<Key, Payload> held_;
};

}  // namespace nav_tangent
