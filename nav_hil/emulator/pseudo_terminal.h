// The emulated device's serial port: a pseudo-terminal whose slave side is published under a
// symbolic link (--link), and the schedule that pulls it and plugs it in again (--vanish-at,
// --vanish-for). (Not pty.h: that would shadow the system's <pty.h> on an -I path.)
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace nav_hil::emulator {

/// The pseudo-terminal: the master is ours, the slave's path is published as --link.
class Pty {
 public:
  explicit Pty(std::string link) : link_(std::move(link)) {}
  ~Pty() { close(); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  /// Opens a new raw pty and points the link at its slave; throws std::runtime_error when
  /// there is no pty or the link cannot be made.
  void open();
  /// Removes the link and closes both sides (the driver sees the port vanish).
  void close();
  bool isOpen() const { return master_ >= 0; }
  /// Bytes from the driver within timeout_ms (empty on timeout).
  std::vector<uint8_t> read(int timeout_ms);
  /// Writes all of `bytes`, or as many as the line takes (the rest is lost, as on a line
  /// that nobody reads).
  void write(const std::vector<uint8_t>& bytes);

 private:
  std::string link_;
  int master_ = -1, slave_ = -1;
};

/// --vanish-at / --vanish-for: the port closes once at `at_s` and a new pty comes back
/// under the same link `for_s` later (a USB-serial adapter pulled and plugged again).
class VanishSchedule {
 public:
  enum class Event { kNone, kGone, kBack };
  /// at_s < 0: the port never vanishes.
  VanishSchedule(double at_s, double for_s) : at_s_(at_s), for_s_(for_s) {}
  /// Closes or reopens `pty` as due at t (s since the start) and says which it did.
  Event update(double t, Pty& pty);

 private:
  double at_s_, for_s_;
  bool vanished_ = false;
};

}  // namespace nav_hil::emulator
