// The localizer tests' harness (localizer_test.cpp, localizer_global_test.cpp): the
// localizer's options for a SmallSim, and runs of scans and odometry through it with the
// errors against the sim's truth.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "nav_kalman/localizer.h"
#include "small_sim.h"

namespace nav_kalman::testing {

inline LocalizerOptions optionsFor(const SmallSim& sim) {
  LocalizerOptions o;
  o.wheel_radius_m = sim.wheel_radius;
  o.wheel_base_m = sim.wheel_base;
  o.mount = sim.mount;
  o.reflectors = sim.reflectors;
  // The generator's uniform noise, as fromWorld() reads it from a world file.
  o.range_sigma_fraction = sim.range_noise_pct / 100.0 / std::sqrt(3.0);
  o.bearing_sigma_rad = sim.bearing_noise_deg / std::sqrt(3.0) * M_PI / 180.0;
  return o;
}

struct Errors {
  double rms_m = 0.0, max_m = 0.0, heading_rms_deg = 0.0;
  int samples = 0;
};

/// Runs `seconds` of scans; each scan is handed over `delay_scans` revolutions after it
/// ended (0: as soon as the revolution ends). Errors count after `settle_s`.
inline Errors run(SmallSim& sim, Localizer& loc, double seconds, double settle_s,
                  int delay_scans = 0, const std::function<void(SmallSim&)>& at_each_scan = {},
                  const std::function<void(const SmallSim::Tick&)>& at_each_tick = {}) {
  Errors e;
  double sum2 = 0.0, head2 = 0.0;
  if (sim.t == 0.0) {
    EXPECT_TRUE(loc.addWheels(sim.wheels()));  // odometry from the start
  }
  std::vector<ReflectorScan> queue;
  const double end = sim.t + seconds;
  while (sim.t < end) {
    if (at_each_scan) at_each_scan(sim);
    std::vector<SmallSim::Tick> ticks;
    queue.push_back(sim.scan(&ticks));
    for (const auto& tick : ticks) {
      EXPECT_TRUE(loc.addWheels(tick.wheels));
      if (at_each_tick) at_each_tick(tick);
      if (loc.initialized() && tick.wheels.t_s > settle_s) {
        const double d = (loc.ekf().state().head<2>() - tick.truth.head<2>()).norm();
        const double h = wrapPi(loc.ekf().state()(kTheta) - tick.truth.z()) * 180.0 / M_PI;
        sum2 += d * d;
        head2 += h * h;
        e.max_m = std::max(e.max_m, d);
        ++e.samples;
      }
    }
    if (static_cast<int>(queue.size()) > delay_scans) {
      loc.addScan(queue.front());
      queue.erase(queue.begin());
    }
  }
  if (e.samples > 0) {
    e.rms_m = std::sqrt(sum2 / e.samples);
    e.heading_rms_deg = std::sqrt(head2 / e.samples);
  }
  return e;
}

/// The localizer's position error at `tick` (m).
inline double positionError(const Localizer& loc, const SmallSim::Tick& tick) {
  return (loc.ekf().state().head<2>() - tick.truth.head<2>()).norm();
}

/// Runs `seconds` of scans, calling `disturb` before each scan, and returns the time of the
/// last wheel sample whose error was >= 2 cm after `from` (-1: none).
inline double lastBadAfter(SmallSim& sim, Localizer& loc, double seconds, double from,
                           const std::function<void(SmallSim&)>& disturb) {
  double last_bad = -1.0;
  run(sim, loc, seconds, 0.0, 0, disturb, [&](const SmallSim::Tick& tick) {
    if (tick.wheels.t_s >= from && positionError(loc, tick) >= 0.02) last_bad = tick.wheels.t_s;
  });
  return last_bad;
}

}  // namespace nav_kalman::testing
