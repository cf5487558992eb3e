// sick_emulator's NAV350 device loop (CoLa-A, landmark mode).
#include "nav350_device.h"

#include <nav_drivers/nav350_protocol.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>
#include <utility>

#include "device_loop.h"

namespace nav_hil::emulator {

namespace c = nav_drivers::nav350;

c::LandmarkData landmarkData(const nav_sim::Nav200Scan& scan) {
  c::LandmarkData d;
  d.wait = 1;
  for (size_t i = 0; i < scan.range_m.size(); ++i) {
    c::Reflector f;
    f.has_polar = true;
    f.dist_mm = std::lround(scan.range_m[i] * 1000.0);
    f.phi_mdeg = std::lround(scan.bearing_rad[i] * 180000.0 / M_PI) % 360000;
    f.has_optional = true;
    f.local_id = static_cast<long long>(i) + 1;
    f.global_id = scan.id[i] >= 0 ? scan.id[i] : 0;
    f.quality = 100;
    f.timestamp_ms = std::lround(
        (scan.stamp_s + scan.scan_time_s * scan.bearing_rad[i] / (2.0 * M_PI)) * 1000.0);
    d.reflectors.push_back(f);
  }
  return d;
}

int runNav350(const Options& o, SimMotion& motion, Pty& pty, FaultInjector& faults) {
  nav_sim::Simulator& sim = motion.sim();
  c::Parser parser;
  int state = c::kStateStandby;
  std::optional<nav_sim::Nav200Scan> latest;
  bool waiting = false;  // a "wait for the next revolution" request is pending
  long requests = 0, answers = 0;
  const double start = now();
  VanishSchedule vanish(o.vanish_at_s, o.vanish_for_s);
  const auto answer = [&](const nav_sim::Nav200Scan& scan) {
    pty.write(faults.apply(c::encode(c::landmarkDataAnswer(landmarkData(scan))), 1));
    ++answers;
  };
  while (!stopRequested() && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    const auto event = vanish.update(t, pty);
    if (event == VanishSchedule::Event::kGone) {
      state = c::kStateStandby;  // a power-cycled device starts in standby
      waiting = false;
    } else if (event == VanishSchedule::Event::kBack) {
      parser = c::Parser{};
    }
    {
      motion.advanceTo(t);
      auto scans = sim.takeScans();
      sim.takePoses();
      sim.takeSonar();
      sim.takeLaser();
      if (!scans.empty()) {
        latest = std::move(scans.back());
        if (waiting && pty.isOpen()) {
          answer(*latest);
          waiting = false;
        }
      }
    }
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(5);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      ++requests;
      if (req.size() == 3 && req[0] == "sMN" && req[1] == "mNEVAChangeState") {
        const auto s = c::parseNumber(req[2]);
        if (!s || *s < 0 || *s > 4) {
          pty.write(faults.apply(c::encode({"sFA", "5"}), 1));  // invalid data
          continue;
        }
        state = static_cast<int>(*s);
        pty.write(faults.apply(c::encode(c::changeStateAnswer({0, state})), 1));
      } else if (req.size() == 4 && req[0] == "sMN" && req[1] == "mNLMDGetData") {
        if (state != c::kStateLandmark) {
          pty.write(faults.apply(c::encode({"sFA", "4"}), 1));  // not in landmark mode
        } else if (req[2] == "1" || !latest) {
          waiting = true;
        } else {
          answer(*latest);
        }
      } else {
        pty.write(faults.apply(c::encode({"sFA", "2"}), 1));  // unknown method
      }
    }
  }
  std::printf("sick_emulator: nav350 answered %ld requests with %ld landmark telegrams\n", requests,
              answers);
  return 0;
}

}  // namespace nav_hil::emulator
