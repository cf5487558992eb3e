// The laser's scans and the sonar ring's echoes in the order of their stamps, before the
// obstacle detector sees them. ROS-free.
//
// Each sensor reaches the detector through its own subscription and tf filter, so the two
// streams arrive interleaved in whatever order the transport had that time, and the
// detector's tracks depend on that order (a cluster that starts or joins a track before
// or after an echo that counts as its miss). Measured on one recorded Fig. 9 run replayed
// three times: the poses bit-identical, the obstacles not (up to 1 mm apart, and the
// live run 1-8 mm from its replays). The sequencer holds a reading until every other
// stream has come up to its stamp, or until a reading window_s newer has come (the other
// stream late or silent), and hands the held readings on oldest first, ties in stream
// order, then in arrival order. Given the same readings within the window, the same order:
// a replay computes what the live node computed.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <variant>
#include <vector>

#include "nav_tangent/obstacle_detector.h"

namespace nav_tangent {

class ReadingSequencer {
 public:
  using Input = std::variant<LaserScanInput, SonarInput>;

  /// stream_count >= 1 streams (0 .. stream_count - 1); window_s >= 0 (0: no waiting for
  /// a stream that is behind, only for one that is level). Throws std::invalid_argument.
  ReadingSequencer(int stream_count, double window_s);

  /// Queues a reading of `stream` (its stamp is the input's stamp_s) and returns the
  /// readings now due, oldest first. A reading older than one already handed on is
  /// handed on at once (counted in late()), as is one with a non-finite stamp (the
  /// detector refuses it and counts it). Throws std::out_of_range for a bad stream.
  std::vector<Input> add(int stream, Input input);

  long late() const { return late_; }
  std::size_t pending() const { return held_.size(); }

 private:
  using Key = std::tuple<double, int, std::uint64_t>;  // stamp, stream, arrival
  double window_s_;
  std::vector<double> latest_;  ///< per stream: the newest stamp seen (-inf before any)
  double newest_;
  double released_;  ///< the newest stamp handed on
  std::uint64_t arrivals_ = 0;
  long late_ = 0;
  std::map<Key, Input> held_;
};

}  // namespace nav_tangent
