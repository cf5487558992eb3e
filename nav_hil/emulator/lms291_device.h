// sick_emulator's LMS291: answers the driver's mode changes on the pty and streams the scans
// of a source (nav_sim's simulator or a recording), through the fault injector.
#pragma once

#include <nav_drivers/recording.h>
#include <nav_sim/simulator.h>

#include <functional>
#include <vector>

#include "device_loop.h"
#include "emulator_options.h"
#include "fault_injector.h"
#include "pseudo_terminal.h"
#include "sim_motion.h"

namespace nav_hil::emulator {

/// The scan (ranges in m, one a beam) the device reports at time t (s since the start); nullptr:
/// nothing yet. The pointer stays valid until the next call.
using LmsSource = std::function<const std::vector<double>*(double)>;

/// The simulator's latest LMS291 scan, the world moving on in real time. Keeps a reference
/// to `motion`.
LmsSource simLms(SimMotion& motion);
/// The record of `records` that `playback` says is due. Keeps references to both.
LmsSource recordedLms(const std::vector<nav_drivers::recording::ScanRecord>& records,
                      const nav_drivers::recording::Playback& playback);

/// Serves the LMS291 on `pty` until a stop request, --duration-s or the end of `running`:
/// answers mode changes (0x20) with ACK + 0xA0 and anything else with NAK; in continuous
/// mode streams 0xB0 scans no faster than the baud rate set allows. A vanished port comes
/// back as a power-cycled sensor (9600 baud, not streaming). Returns the exit code (0).
int runLms(const Options& o, const LmsSource& source, const Running& running, Pty& pty,
           FaultInjector& faults);

}  // namespace nav_hil::emulator
