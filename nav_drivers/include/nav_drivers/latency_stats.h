// Latency samples and their percentiles (ROS-free): the bridge keeps two of these (LCM
// receive -> ROS publish, /wheel_cmd receipt -> motor command sent) for diagnostics.
#pragma once

#include <cstddef>
#include <vector>

namespace nav_drivers {

class LatencyStats {
 public:
  /// Keeps the most recent `capacity` samples (a ring), so a long run costs no more.
  explicit LatencyStats(size_t capacity = 10000);
  void add(double seconds);  ///< negative or non-finite samples are ignored
  /// The q-quantile (0..1, nearest rank) of the kept samples; 0 when there are none.
  double percentile(double q) const;
  size_t count() const { return samples_.size(); }
  long total() const { return total_; }  ///< samples ever added

 private:
  std::vector<double> samples_;
  size_t capacity_;
  size_t next_ = 0;
  long total_ = 0;
};

}  // namespace nav_drivers
