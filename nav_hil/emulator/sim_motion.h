// How sick_emulator's simulator moves on: by itself (a slow left circle from the world's
// start, for a device tested alone), or closed loop where nav_sim's simulator has the robot
// (a TruthFeed: the device answers from where the robot really is).
#pragma once

#include <nav_sim/simulator.h>

#include "truth_feed.h"

namespace nav_hil::emulator {

class SimMotion {
 public:
  /// `feed` null: `sim` drives the circle (its command is set here). Otherwise the robot is
  /// placed at the feed's pose at each step and moved on by its speed within the step
  /// (`sim` must have been built with wheels_follow_command); before the first sample it
  /// stands at the world's start. Keeps references to both.
  SimMotion(nav_sim::Simulator& sim, const TruthFeed* feed);

  /// Advances the simulator to t (s since the emulator's start, device_loop's clock).
  void advanceTo(double t);
  nav_sim::Simulator& sim() { return sim_; }

 private:
  nav_sim::Simulator& sim_;
  const TruthFeed* feed_;
  double start_s_;  ///< device_loop's now() at construction (t = 0)
  double sim_t_ = 0.0;
};

}  // namespace nav_hil::emulator
