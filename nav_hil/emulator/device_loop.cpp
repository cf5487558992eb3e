// The clock and the stop flag of sick_emulator's device loops.
#include "device_loop.h"

#include <chrono>
#include <csignal>

namespace nav_hil::emulator {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int /*sig*/) { g_stop = 1; }

}  // namespace

double now() {
  using std::chrono::steady_clock;
  return std::chrono::duration<double>(steady_clock::now().time_since_epoch()).count();
}

void installStopHandlers() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

bool stopRequested() { return g_stop != 0; }

}  // namespace nav_hil::emulator
