// sick_emulator's closed loop: where nav_sim's simulator has the robot, received over LCM
// (channel NAV_SIM_TRUTH, nav_hil_lcm::sim_truth_t, sent by nav_hil/SimLinkNodelet at the
// simulator's encoder rate).
#pragma once

#include <nav_sim/simulator.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace lcm {
class LCM;
}

namespace nav_hil::emulator {

/// One truth message and when it arrived.
struct TruthSample {
  double received_s = 0.0;  ///< device_loop's now() at arrival
  double sim_t_s = 0.0;     ///< the simulator's time
  nav_sim::Pose2 pose;      ///< base_link in map
  double v_mps = 0.0, omega_radps = 0.0;
};

/// How far a sample is carried forward (or back) by its own speed (s): beyond this the feed
/// is late (the simulator paused or gone) and the robot is held where the last sample had it.
constexpr double kMaxExtrapolationS = 0.05;

/// `s` moved by its speed to time `t_s` (device_loop's clock; before its arrival too), for
/// at most kMaxExtrapolationS either way.
nav_sim::Pose2 poseAt(const TruthSample& s, double t_s);

/// Receives the truth on a thread of its own from construction to destruction.
class TruthFeed {
 public:
  /// Throws std::runtime_error when the LCM URL cannot be opened.
  TruthFeed(const std::string& lcm_url, const std::string& channel);
  ~TruthFeed();
  TruthFeed(const TruthFeed&) = delete;
  TruthFeed& operator=(const TruthFeed&) = delete;

  /// The newest sample; nullopt before the first.
  std::optional<TruthSample> latest() const;
  long received() const { return received_; }
  long malformed() const { return malformed_; }

 private:
  std::unique_ptr<lcm::LCM> lcm_;
  std::atomic<bool> running_{true};
  std::atomic<long> received_{0}, malformed_{0};
  mutable std::mutex mutex_;
  std::optional<TruthSample> latest_;
  std::thread thread_;
};

}  // namespace nav_hil::emulator
