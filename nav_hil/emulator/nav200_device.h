// sick_emulator's NAV200: answers the driver's requests on the pty with the positions of a
// source (nav_sim's simulator or a recording), through the fault injector.
#pragma once

#include <nav_drivers/nav200_protocol.h>
#include <nav_drivers/recording.h>
#include <nav_sim/simulator.h>

#include <functional>
#include <optional>
#include <vector>

#include "device_loop.h"
#include "emulator_options.h"
#include "fault_injector.h"
#include "pseudo_terminal.h"
#include "sim_motion.h"

namespace nav_hil::emulator {

/// What the device reports at time t (s since the start); nullopt: nothing yet.
using Nav200Source = std::function<std::optional<nav_drivers::nav200::Position>(double)>;

/// The simulator's positioning-mode pose at time t, the world moving on in real time
/// (quality from the reflectors seen, kQualityNoPosition below three). Keeps a reference
/// to `motion`.
Nav200Source simNav200(SimMotion& motion);
/// The record of `records` that `playback` says is due. Keeps references to both.
Nav200Source recordedNav200(const std::vector<nav_drivers::recording::Nav200Record>& records,
                            const nav_drivers::recording::Playback& playback);

/// Serves the NAV200 on `pty` until a stop request, --duration-s or the end of `running`:
/// standby 'S','A', download 'D','A' / 'D','R', positioning 'P','A', position requests
/// 'P','P' / 'P','v' with the source's position at the request (kQualityInvalid before the first
/// one), an error telegram for anything else. Returns the exit code (0).
int runNav200(const Options& o, const Nav200Source& source, const Running& running, Pty& pty,
              FaultInjector& faults);

}  // namespace nav_hil::emulator
