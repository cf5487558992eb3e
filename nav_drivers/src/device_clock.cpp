#include "nav_drivers/device_clock.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace nav_drivers {
namespace {

/// A reboot: the device's stamps back by more than this from one packet to the next (s).
constexpr double kBackJumpS = 0.5;
/// A clock set forward: the stamps on by more than this from one packet to the next (s).
constexpr double kForwardJumpS = 60.0;
/// A packet this much earlier than the line (s) cannot have been sent when stamped: the
/// device's clock was set forward, or the PC's back.
constexpr double kEarlyS = 0.1;
/// The drift is fitted once the bins span this many bins; before that it is 0.
constexpr int kDriftBins = 5;

}  // namespace

void DeviceClockOptions::validate() const {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("DeviceClockOptions: ") + what);
  };
  require(std::isfinite(bin_s) && bin_s > 0.0, "bin_s must be > 0");
  require(window_bins >= 2, "window_bins must be >= 2");
  require(std::isfinite(late_s) && late_s >= 0.0, "late_s must be >= 0");
  require(std::isfinite(reset_after_s) && reset_after_s > 0.0, "reset_after_s must be > 0");
}

DeviceClock::DeviceClock(const DeviceClockOptions& options) : options_(options) {
  options_.validate();
}

void DeviceClock::reset() {
  bins_.clear();
  offset_s_ = 0.0;
  drift_ = 0.0;
  late_since_s_ = -1.0;
}

double DeviceClock::toPc(double device_t_s) const {
  return device_t_s + offset_s_ + drift_ * device_t_s;
}

DeviceClock::Stamp DeviceClock::stampOf(double pc_arrival_s, double device_t_s) const {
  Stamp s;
  s.pc_t_s = toPc(device_t_s);
  s.delay_s = pc_arrival_s - s.pc_t_s;
  s.late = options_.late_s > 0.0 && s.delay_s > options_.late_s;
  return s;
}

void DeviceClock::fit() {
  // The bins whose second is over (the newest may so far hold only a packet of a burst);
  // until there are two of them, all.
  std::vector<const Bin*> use;
  for (const Bin& b : bins_) use.push_back(&b);
  if (use.size() > 2) use.pop_back();
  const bool spans = use.back()->index - use.front()->index >= kDriftBins;
  if (!spans) {
    // Too short for a drift: the least offset.
    drift_ = 0.0;
    offset_s_ = (*std::min_element(use.begin(), use.end(), [](const Bin* a, const Bin* b) {
                  return a->offset_s < b->offset_s;
                }))->offset_s;
    return;
  }
  // The lower convex hull of (device time, offset); offsets relative to the first bin's,
  // so that no precision is lost to a PC clock of 1.8e9 s.
  const double ref = use.front()->offset_s;
  auto y = [ref](const Bin* b) { return b->offset_s - ref; };
  std::vector<const Bin*> hull;
  for (const Bin* b : use) {
    while (hull.size() >= 2) {
      const Bin* p = hull[hull.size() - 2];
      const Bin* q = hull.back();
      // Drop q when it lies on or above the segment p..b.
      const double cross = (q->device_t_s - p->device_t_s) * (y(b) - y(p)) -
                           (y(q) - y(p)) * (b->device_t_s - p->device_t_s);
      if (cross > 0.0) break;
      hull.pop_back();
    }
    hull.push_back(b);
  }
  // The line below every bin that is highest at their mean device time: the hull's edge
  // over that time. Bins whose packets were all held back lie above it and do not count.
  double mean = 0.0;
  for (const Bin* b : use) mean += b->device_t_s;
  mean /= static_cast<double>(use.size());
  size_t k = 0;
  while (k + 2 < hull.size() && hull[k + 1]->device_t_s < mean) ++k;
  const Bin* a = hull[k];
  const Bin* b = hull[std::min(k + 1, hull.size() - 1)];
  drift_ = b->device_t_s > a->device_t_s ? (y(b) - y(a)) / (b->device_t_s - a->device_t_s) : 0.0;
  offset_s_ = ref + y(a) - drift_ * a->device_t_s;
}

DeviceClock::Stamp DeviceClock::observe(double pc_arrival_s, double device_t_s) {
  // (1) A reboot or a clock set: start again.
  if (valid() && (device_t_s < last_device_t_s_ - kBackJumpS ||
                  device_t_s > last_device_t_s_ + kForwardJumpS ||
                  (options_.late_s > 0.0 && pc_arrival_s < toPc(device_t_s) - kEarlyS))) {
    reset();
    ++resets_;
  }
  last_device_t_s_ = device_t_s;
  // (2) The least offset of the packet's bin; the window slides on with the newest bin.
  const double offset = pc_arrival_s - device_t_s;
  const auto index = static_cast<int64_t>(std::floor(device_t_s / options_.bin_s));
  //     The line is fitted again only when a bin it uses has changed: once a second
  //     (the newest bin's packets do not count until its second is over).
  bool changed = false;
  if (bins_.empty() || index > bins_.back().index) {
    bins_.push_back(Bin{index, device_t_s, offset});
    changed = true;
  } else {
    for (auto it = bins_.rbegin(); it != bins_.rend(); ++it) {
      if (it->index == index) {
        if (offset < it->offset_s) {
          *it = Bin{index, device_t_s, offset};
          changed = it != bins_.rbegin() || bins_.size() <= 2;
        }
        break;
      }
    }
  }
  while (bins_.front().index <= bins_.back().index - options_.window_bins) bins_.pop_front();
  if (changed) fit();
  // (3) The stamp, the delay, and whether the packet is late; late for reset_after_s
  //     on end: the clocks' relation has changed, learn it again from this packet.
  const Stamp s = stampOf(pc_arrival_s, device_t_s);
  if (!s.late) {
    late_since_s_ = -1.0;
    return s;
  }
  if (late_since_s_ < 0.0) late_since_s_ = pc_arrival_s;
  if (pc_arrival_s - late_since_s_ >= options_.reset_after_s) {
    reset();
    ++resets_;
    return observe(pc_arrival_s, device_t_s);
  }
  ++late_;
  return s;
}

}  // namespace nav_drivers
