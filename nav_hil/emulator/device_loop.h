// What sick_emulator's device loops (nav200_device, lms291_device, nav350_device) share:
// the clock, the stop request of SIGINT / SIGTERM, and the end of a recording.
#pragma once

#include <functional>

namespace nav_hil::emulator {

/// Seconds on the steady clock (only differences mean anything).
double now();

/// Makes SIGINT and SIGTERM request a stop: the loops end and print their counts.
void installStopHandlers();
/// True once SIGINT or SIGTERM arrived.
bool stopRequested();

/// False once the source has nothing more to give (a recording played to its end); the
/// argument is the time in s since the emulator's start.
using Running = std::function<bool(double)>;

}  // namespace nav_hil::emulator
