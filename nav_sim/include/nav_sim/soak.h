// Soak run checks (scripts/soak.sh, soak_monitor), ROS-free: the resources of every
// process of a run sampled from /proc, and the rules that fail a long run.
//
//   - resident memory of a process growing by more than rss_growth_max (10 %) from the
//     end of the warm-up (the first 5 minutes of wall time) to the end;
//   - open file descriptors or threads of a process growing: the most in the last quarter
//     of the run after the warm-up above the most in its first quarter;
//   - the localization error over loc_error_max_m (2 cm) outside the settle_s (2 s) after
//     each disturbance.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace nav_sim {

/// One process at one instant. name: the ROS node name (`__name:=`), else the command.
struct ProcessSample {
  double wall_s = 0.0;  ///< since the soak started
  int pid = 0;
  std::string name;
  double rss_mb = 0.0;
  int threads = 0;
  int fds = 0;
};

/// The process root_pid and all its descendants, read from /proc (Linux; roslaunch puts
/// each node in a session of its own, so a process group would not hold them). Processes
/// that end while being read are left out.
std::vector<ProcessSample> sampleProcessTree(int root_pid, double wall_s);

struct SoakLimits {
  double warmup_wall_s = 300.0;
  double rss_growth_max = 0.10;
  double loc_error_max_m = 0.02;
  double settle_s = 2.0;
};

/// Per process over the run: what the rules above look at.
struct ProcessTrend {
  std::string name;
  double rss_mb_at_warmup = 0.0, rss_mb_end = 0.0, rss_growth = 0.0;
  int threads_first = 0, threads_last = 0;  ///< most in the first / last quarter
  int fds_first = 0, fds_last = 0;
};

std::vector<ProcessTrend> processTrends(const std::vector<ProcessSample>& samples,
                                        const SoakLimits& limits);

/// The failures of a soak (empty: it passed), one line each. errors: (sim s, m), the
/// localization error at most once a sim second; disturbances: their sim times.
std::vector<std::string> soakFailures(const std::vector<ProcessTrend>& trends,
                                      const std::vector<std::pair<double, double>>& errors,
                                      const std::vector<double>& disturbances_s,
                                      const SoakLimits& limits);

/// PNG: resident memory of each process against wall time, and the localization error
/// against sim time with the disturbances and the 2 cm line. False if not written.
bool writeSoakPlot(const std::vector<ProcessSample>& samples,
                   const std::vector<std::pair<double, double>>& errors,
                   const std::vector<double>& disturbances_s, const SoakLimits& limits,
                   const std::string& path);

}  // namespace nav_sim
