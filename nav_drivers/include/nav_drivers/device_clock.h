// A device's clock against the PC's (ROS-free): the microcontroller and the ultrasonic
// board stamp their packets from their own clocks, which count from their own boot and
// drift (crystals: tens to a hundred ppm), so a packet's stamp says nothing about the PC
// clock until the two are related. From the packets' arrival:
//
//   offset_i = arrival_i (PC) - stamp_i (device) = clock offset + drift * stamp_i + delay_i
//
// with delay_i >= the link's least delay: jitter and bursts (packets held back and then
// delivered together) only ever make an offset larger. So the least offset of each bin of
// bin_s device seconds is kept (one packet of it got through quickly), and over the last
// window_bins bins whose second is over, the line below all of them that is highest at
// their mean time (the edge of their lower convex hull there) gives offset and drift: a
// bin whose packets were all held back lies above it and does not count. A packet's stamp
// in PC time is then stamp + line(stamp), its delivery delay arrival minus that. The
// link's least delay cannot be told from the clocks' offset: it stays in the stamps (on
// the robot's Ethernet, well under a millisecond).
//
// Re-learned from scratch (resets() counts it) when the device's stamps go back by more
// than 0.5 s or forward by more than 60 s from one packet to the next (a reboot), when a
// packet arrives 0.1 s before the line says it was stamped (a clock set), or when
// every packet has been late by more than late_s for reset_after_s (a clock step on either
// side). With late_s 0 (a replayed log) no packet is judged late or early.
#pragma once

#include <cstdint>
#include <deque>

namespace nav_drivers {

struct DeviceClockOptions {
  double bin_s = 1.0;          ///< device seconds per bin (its quickest packet is kept)
  int window_bins = 30;        ///< bins the line is fitted over (>= 2)
  double late_s = 0.5;         ///< delay beyond which a packet is late; 0: never
  double reset_after_s = 3.0;  ///< every packet late this long (s): re-learn the clock
  void validate() const;       ///< throws std::invalid_argument naming the field
};

class DeviceClock {
 public:
  explicit DeviceClock(const DeviceClockOptions& options = {});

  struct Stamp {
    double pc_t_s = 0.0;   ///< the packet's stamp in PC time
    double delay_s = 0.0;  ///< arrival minus pc_t_s: its delivery delay (>= 0 up to jitter)
    bool late = false;     ///< delay_s > late_s
  };

  /// One packet, stamped device_t_s by the device, arrived at pc_arrival_s.
  Stamp observe(double pc_arrival_s, double device_t_s);
  /// A device time in PC time (the current line; the device time itself before any packet).
  double toPc(double device_t_s) const;
  /// A packet's stamp, delay and lateness on the current line, learning nothing from it
  /// (another stream of the same device, e.g. the microcontroller's status).
  Stamp stampOf(double pc_arrival_s, double device_t_s) const;

  bool valid() const { return !bins_.empty(); }
  /// The line's offset at device time 0 (s) and its drift (ppm: positive when the device
  /// clock runs slow against the PC's).
  double offsetS() const { return offset_s_; }
  double driftPpm() const { return drift_ * 1e6; }
  long resets() const { return resets_; }
  long lateCount() const { return late_; }

 private:
  struct Bin {
    int64_t index = 0;
    double device_t_s = 0.0;
    double offset_s = 0.0;  ///< the least arrival - stamp in the bin
  };
  void reset();
  void fit();

  DeviceClockOptions options_;
  std::deque<Bin> bins_;
  double offset_s_ = 0.0, drift_ = 0.0;
  double last_device_t_s_ = 0.0;
  double late_since_s_ = -1.0;  ///< < 0: the last packet was not late
  long resets_ = 0, late_ = 0;
};

}  // namespace nav_drivers
