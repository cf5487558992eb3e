// sick_emulator's NAV350: a landmark-mode device speaking CoLa-A on the pty, answering with
// the reflectors of nav_sim's simulated head revolutions, through the fault injector.
#pragma once

#include <nav_drivers/nav350_protocol.h>
#include <nav_sim/simulator.h>

#include "emulator_options.h"
#include "fault_injector.h"
#include "pseudo_terminal.h"
#include "sim_motion.h"

namespace nav_hil::emulator {

/// One head revolution as the landmark data of an mNLMDGetData answer: per reflector the
/// range (mm), bearing (mdeg, modulo 360000), the world's id as global id (0: none), quality
/// 100 and the time the beam passed it (ms, simulator time); wait 1.
nav_drivers::nav350::LandmarkData landmarkData(const nav_sim::Nav200Scan& scan);

/// Serves the NAV350 on `pty` until a stop request or --duration-s, the simulator moving
/// on in real time: mNEVAChangeState (states 0..4, else sFA 5), mNLMDGetData in the
/// landmark state with the latest revolution's reflectors (range, bearing, the world's id
/// as global id; wait 1, or no revolution yet, holds the answer until the next revolution
/// is complete), sFA 4 outside the landmark state, sFA 2 for anything else. A vanished
/// port comes back as a power-cycled device (standby). Returns the exit code (0).
int runNav350(const Options& o, SimMotion& motion, Pty& pty, FaultInjector& faults);

}  // namespace nav_hil::emulator
