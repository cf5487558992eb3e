// sick_emulator's NAV200 device loop and its position sources.
#include "nav200_device.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace nav_hil::emulator {
namespace {

/// The NAV200's replies to one request.
std::vector<nav_drivers::nav200::Telegram> nav200Reply(
    const nav_drivers::nav200::Telegram& req,
    const std::optional<nav_drivers::nav200::Position>& position) {
  namespace n = nav_drivers::nav200;
  const std::string key{req.mode, req.function};
  if (key == "SA" || key == "DA" || key == "PA") return {{req.mode, req.function, {}}};
  if (key == "DR" && req.data.size() == 10) return {{'D', 'R', {req.data[0], req.data[1]}}};
  if ((key == "PP" && req.data.empty()) || (key == "Pv" && req.data.size() == 4)) {
    n::Position p;
    if (position) {
      p = *position;
    } else {
      p.quality = n::kQualityInvalid;
    }
    return {n::positionReply(p)};
  }
  // Unknown command (group 1: telegram traffic; code 1: unknown command).
  return {n::errorReply(req.mode, n::Error{req.function, 1, 1, 1})};
}

}  // namespace

Nav200Source simNav200(SimMotion& motion) {
  return [&motion](double t) {
    namespace n = nav_drivers::nav200;
    motion.advanceTo(t);
    nav_sim::Simulator& sim = motion.sim();
    sim.takePoses();  // the periodic poses: this device answers with the pose at the request
    sim.takeScans();
    sim.takeSonar();
    sim.takeLaser();
    const nav_sim::Nav200Pose pose = sim.nav200PoseNow();
    n::Position p;
    p.x_m = pose.sensor.x;
    p.y_m = pose.sensor.y;
    p.heading_rad = pose.sensor.yaw;
    p.reflectors = pose.quality;
    p.quality = pose.quality >= 3 ? std::min(100, 40 + 10 * pose.quality) : n::kQualityNoPosition;
    return std::optional<n::Position>(p);
  };
}

Nav200Source recordedNav200(const std::vector<nav_drivers::recording::Nav200Record>& records,
                            const nav_drivers::recording::Playback& playback) {
  return [&records, &playback](double t) {
    std::optional<nav_drivers::nav200::Position> p;
    const long i = playback.due(t);
    if (i < 0) return p;
    const auto& r = records[static_cast<size_t>(i)];
    p.emplace();
    p->x_m = r.x_m;
    p->y_m = r.y_m;
    p->heading_rad = r.heading_rad;
    p->quality = r.quality;
    p->reflectors = r.reflectors;
    return p;
  };
}

int runNav200(const Options& o, const Nav200Source& source, const Running& running, Pty& pty,
              FaultInjector& faults) {
  namespace n = nav_drivers::nav200;
  n::Parser parser;
  long requests = 0;
  const double start = now();
  VanishSchedule vanish(o.vanish_at_s, o.vanish_for_s);
  while (!stopRequested() && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    if (!running(t)) {
      std::printf("sick_emulator: the recording is over\n");
      break;
    }
    if (vanish.update(t, pty) == VanishSchedule::Event::kBack) parser = n::Parser{};
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(10);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      ++requests;
      // The position at the instant the request came in (the device measures on request).
      const auto position = source(now() - start);
      for (const auto& reply : nav200Reply(req, position)) {
        pty.write(faults.apply(n::encode(reply), 1));
      }
    }
  }
  std::printf("sick_emulator: nav200 answered %ld requests\n", requests);
  return 0;
}

}  // namespace nav_hil::emulator
