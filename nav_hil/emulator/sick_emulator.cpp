// sick_emulator: a SICK NAV200, NAV350 or LMS291 on a pseudo-terminal, fed by nav_sim's
// simulator in a nav_world world (the robot drives a slow circle from the world's start, or,
// closed loop with --truth-lcm, goes where nav_sim's simulator has the robot: the truth that
// nav_hil/SimLinkNodelet sends on LCM) or (NAV200 and LMS291) by a recording of a real device's
// output (nav_drivers/recording.h; `bag_to_recording` writes one from a rosbag), with fault
// injection. The drivers talk to it exactly as to the device on RS-232.
//
//   rosrun nav_hil sick_emulator --device nav200|nav350|lms291 --link PATH
//       (--world W.yaml [--truth-lcm URL [--truth-channel NAV_SIM_TRUTH]]
//        | --recording FILE [--loop 1])
//       [--corrupt P] [--truncate P] [--bad-checksum P] [--noise P]
//       [--vanish-at S --vanish-for S] [--seed N] [--duration-s S]
//
// Exit codes: 0 after SIGINT / SIGTERM, --duration-s or the end of a recording; 2 for a bad
// command line (EMULATOR_ARG or the usage on stderr); 1 when the world, the recording or
// the pty fails (EMULATOR_FAILED).
//
// A recording is played back in real time from the emulator's start: each NAV200 request
// is answered with the record due then, the LMS291 streams the scan due then. Without
// --loop the emulator ends one record spacing after the last record.
//
// --link is a symbolic link to the pty's slave side (what the driver opens as its port).
// Fault probabilities apply per reply telegram: one byte flipped, the telegram cut short,
// its checksum broken, or a burst of 1..40 random bytes sent before it. --vanish-at closes
// the port (the link disappears) at that time for --vanish-for seconds, then a new pty
// appears under the same link, as a USB-serial adapter that is pulled and plugged again.
//
// NAV350 (--device nav350, a landmark-mode device speaking CoLa-A): answers
// mNEVAChangeState, and mNLMDGetData in the landmark state with the reflectors of the
// simulator's head revolutions (range, bearing, the world's id as global id; wait 1 holds
// the answer until the next revolution is complete); sFA 4 outside the landmark state,
// sFA 2 for anything else.
// NAV200: answers standby 'S','A', download 'D','A' / 'D','R', positioning 'P','A', and
// position requests 'P','P' / 'P','v' with the simulator's positioning-mode pose at the
// instant of the request (the head's quality, 0xFE when fewer than three reflectors are
// visible); anything else gets an error telegram. LMS291: answers mode changes (0x20: baud rates,
// continuous output) with ACK + 0xA0, then streams 0xB0 scans of 181 values in mm, no faster than
// the baud rate allows (about 10 scans/s at 38400 baud).
//
// The parts, in this folder: emulator_options (the command line), pseudo_terminal (the pty,
// --link, vanish and replug), fault_injector, device_loop (clock, stop flag),
// nav200_device, lms291_device, nav350_device (the device loops and their sources),
// sim_motion and truth_feed (the simulator moving on by itself or closed loop).
#include <nav_drivers/recording.h>
#include <nav_sim/simulator.h>
#include <nav_world/world.h>

#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "device_loop.h"
#include "emulator_options.h"
#include "fault_injector.h"
#include "lms291_device.h"
#include "nav200_device.h"
#include "nav350_device.h"
#include "pseudo_terminal.h"
#include "sim_motion.h"
#include "truth_feed.h"

namespace {

namespace em = nav_hil::emulator;

/// The simulator in --world. Closed loop (--truth-lcm), it follows nav_sim's robot: its
/// wheels take the truth's speeds as they are, with no slip or radius error of their own,
/// and the disturbances are nav_sim's (its pose jumps are in the truth).
std::unique_ptr<nav_sim::Simulator> makeSimulator(const em::Options& o) {
  using namespace nav_world;
  const bool closed_loop = !o.truth_lcm.empty();
  World world = loadWorld(
      o.world,
      kRoom | kRobot | kStart | kObstacles | kReflectors | kSensors | kDisturbances | kGoal,
      kGoal | kDisturbances | kObstacles);
  if (closed_loop) world.disturbances.clear();
  nav_sim::SimOptions so = nav_sim::simOptionsFromWorld(world, nav_sim::SimOptions{});
  so.seed = o.seed;
  // The emulated NAV350 holds the layout (its global ids); the driver's use_device_ids
  // decides whether the localizer sees them.
  so.nav200_report_ids = true;
  if (closed_loop) {
    so.wheels_follow_command = true;
    so.slip_sigma = 0.0;
    so.left_wheel_radius_error = 0.0;
  }
  return std::make_unique<nav_sim::Simulator>(world, so);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<em::Options> parsed = em::parseOptions(argc, argv);
  if (!parsed) return 2;
  const em::Options& o = *parsed;
  em::installStopHandlers();
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    namespace rec = nav_drivers::recording;
    std::unique_ptr<nav_sim::Simulator> sim;
    std::vector<rec::Nav200Record> nav200_records;
    std::vector<rec::ScanRecord> scan_records;
    std::vector<double> times;
    std::unique_ptr<em::TruthFeed> feed;
    std::unique_ptr<em::SimMotion> motion;
    if (!o.world.empty()) {
      sim = makeSimulator(o);
      if (!o.truth_lcm.empty()) {
        feed = std::make_unique<em::TruthFeed>(o.truth_lcm, o.truth_channel);
        std::printf("sick_emulator: closed loop on %s (%s)\n", o.truth_channel.c_str(),
                    o.truth_lcm.c_str());
      }
      motion = std::make_unique<em::SimMotion>(*sim, feed.get());
    } else if (o.device == "nav200") {
      nav200_records = rec::loadNav200(o.recording);  // RecordingError names file and line
      for (const auto& r : nav200_records) times.push_back(r.t_s);
    } else {
      scan_records = rec::loadLms(o.recording);
      for (const auto& r : scan_records) times.push_back(r.t_s);
    }
    std::optional<rec::Playback> playback;
    if (!times.empty()) {
      playback.emplace(times, o.loop);
      std::printf("sick_emulator: playing %zu records (%.1f s) of %s%s\n", times.size(),
                  playback->duration(), o.recording.c_str(), o.loop ? ", looped" : "");
    }
    const em::Running running = [&](double t) { return !playback || playback->running(t); };
    em::Pty pty(o.link);
    pty.open();
    em::FaultInjector faults(o);
    int rc = 0;
    if (o.device == "nav350") {
      rc = em::runNav350(o, *motion, pty, faults);
    } else if (o.device == "nav200") {
      const em::Nav200Source source =
          motion ? em::simNav200(*motion) : em::recordedNav200(nav200_records, *playback);
      rc = em::runNav200(o, source, running, pty, faults);
    } else {
      const em::LmsSource source =
          motion ? em::simLms(*motion) : em::recordedLms(scan_records, *playback);
      rc = em::runLms(o, source, running, pty, faults);
    }
    faults.report();
    if (feed) {
      std::printf("sick_emulator: %ld truth messages received, %ld malformed\n", feed->received(),
                  feed->malformed());
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sick_emulator: EMULATOR_FAILED: %s\n", e.what());
    return 1;
  }
}
