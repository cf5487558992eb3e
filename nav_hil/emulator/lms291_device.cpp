// sick_emulator's LMS291 device loop and its scan sources.
#include "lms291_device.h"

#include <nav_drivers/lms2xx_protocol.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <thread>

namespace nav_hil::emulator {

LmsSource simLms(SimMotion& motion) {
  return [&motion, latest = std::vector<double>{}](double t) mutable {
    motion.advanceTo(t);
    nav_sim::Simulator& sim = motion.sim();
    for (auto& s : sim.takeLaser()) latest.assign(s.ranges.begin(), s.ranges.end());
    sim.takePoses();
    sim.takeScans();
    sim.takeSonar();
    return latest.empty() ? nullptr : &latest;
  };
}

LmsSource recordedLms(const std::vector<nav_drivers::recording::ScanRecord>& records,
                      const nav_drivers::recording::Playback& playback) {
  return [&records, &playback](double t) -> const std::vector<double>* {
    const long i = playback.due(t);
    return i < 0 ? nullptr : &records[static_cast<size_t>(i)].ranges_m;
  };
}

int runLms(const Options& o, const LmsSource& source, const Running& running, Pty& pty,
           FaultInjector& faults) {
  namespace l = nav_drivers::lms2xx;
  l::Parser parser;
  bool streaming = false;
  int baud = 9600;
  // The scan on the line: its bytes take 10 bits each at the baud rate, so the driver has
  // the whole telegram that long after the scan (it stamps the scan by that line time).
  std::optional<std::vector<uint8_t>> on_line;
  double on_line_until_t = 0.0;
  long scans = 0;
  const double start = now();
  VanishSchedule vanish(o.vanish_at_s, o.vanish_for_s);
  while (!stopRequested() && (o.duration_s <= 0.0 || now() - start < o.duration_s)) {
    const double t = now() - start;
    if (!running(t)) {
      std::printf("sick_emulator: the recording is over\n");
      break;
    }
    const auto event = vanish.update(t, pty);
    if (event == VanishSchedule::Event::kGone) {
      streaming = false;  // a power-cycled sensor starts over: 9600 baud, no output
      baud = 9600;
      on_line.reset();
    } else if (event == VanishSchedule::Event::kBack) {
      parser = l::Parser{};
    }
    const std::vector<double>* latest = source(t);
    if (!pty.isOpen()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const auto bytes = pty.read(2);
    for (const auto& req : parser.feed(bytes.data(), bytes.size())) {
      if (req.command != l::kCmdChangeMode || req.data.size() != 1) {
        pty.write({0x15});  // NAK
        continue;
      }
      const uint8_t mode = req.data[0];
      const uint8_t status = 0x10;
      pty.write({0x06});  // ACK, then the 0xA0 reply
      pty.write(
          faults.apply(l::encode({l::kAddressSensor, l::kReplyChangeMode, {0x00, status}}), 2));
      if (mode == l::kModeContinuous) streaming = true;
      if (mode == 0x25) streaming = false;
      if (mode == l::kMode38400) baud = 38400;
      if (mode == l::kMode19200) baud = 19200;
      if (mode == l::kMode9600) baud = 9600;
      if (mode == l::kMode500k) baud = 500000;
    }
    if (on_line && t >= on_line_until_t) {
      pty.write(faults.apply(*on_line, 2));
      ++scans;
      on_line.reset();
    }
    if (!streaming) on_line.reset();
    // The next scan goes on the line as soon as the last one is through.
    if (streaming && latest && !on_line) {
      on_line = l::encode(l::scanReply(*latest));
      on_line_until_t = t + static_cast<double>(on_line->size()) * 10.0 / baud;
    }
  }
  std::printf("sick_emulator: lms291 sent %ld scans\n", scans);
  return 0;
}

}  // namespace nav_hil::emulator
