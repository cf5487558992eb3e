// Recorded device output for the emulators (ROS-free): what a NAV200 answered or an
// LMS291 scanned on a real run, as text, so that sick_emulator can serve it again over a
// pseudo-terminal instead of the simulator's world. `rosrun nav_drivers bag_to_recording`
// writes these files from a rosbag of a run (/nav200/pose, /scan).
//
// One record per line, comma-separated; blank lines and lines starting with '#' are
// skipped; times (s, from any origin) strictly increase.
//   NAV200:  t, x_m, y_m, heading_rad, quality (0..100, 254, 255), reflectors (0..32)
//   LMS291:  t, r_0, ..., r_n-1   ranges in m, beam i at -90 deg + i * 180 / (n - 1)
//            ("inf": no echo); every line has the same n (181 or 361)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace nav_drivers::recording {

/// "FILE:LINE: what is wrong".
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Nav200Record {
  double t_s;
  double x_m, y_m, heading_rad;
  int quality;
  int reflectors;
};

struct ScanRecord {
  double t_s;
  std::vector<double> ranges_m;
};

std::vector<Nav200Record> loadNav200(const std::string& path);
std::vector<ScanRecord> loadLms(const std::string& path);
/// The same, from text (tests); `source` names it in errors.
std::vector<Nav200Record> parseNav200(const std::string& text, const std::string& source);
std::vector<ScanRecord> parseLms(const std::string& text, const std::string& source);

/// Plays records back against a clock that starts at 0: due(t) gives the index of the
/// last record whose time (relative to the first) is <= t, or -1 before the first. With
/// loop, the recording starts over after its last record (one mean period later).
class Playback {
 public:
  Playback(std::vector<double> times_s, bool loop);
  long due(double t_s) const;
  double duration() const { return duration_s_; }
  /// False once a recording without loop is over: one mean record spacing after its
  /// last record (which stays current that long, as every other one does).
  bool running(double t_s) const { return loop_ || t_s < period_s_; }

 private:
  std::vector<double> times_;  ///< relative to the first record
  bool loop_;
  double duration_s_ = 0.0;  ///< last relative time
  double period_s_ = 0.0;    ///< one loop: duration plus one mean record spacing
};

}  // namespace nav_drivers::recording
