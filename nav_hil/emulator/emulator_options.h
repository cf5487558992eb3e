// sick_emulator's command line: the Options and their parser (usage in sick_emulator.cpp).
#pragma once

#include <optional>
#include <string>

namespace nav_hil::emulator {

struct Options {
  std::string device, link, world, recording;
  /// Closed loop: the LCM URL on which nav_hil/SimLinkNodelet sends nav_sim's truth ("": the
  /// robot drives a circle of its own), and the channel.
  std::string truth_lcm, truth_channel = "NAV_SIM_TRUTH";
  bool loop = false;
  double corrupt = 0.0, truncate = 0.0, bad_checksum = 0.0, noise = 0.0;
  double vanish_at_s = -1.0, vanish_for_s = 1.0, duration_s = 0.0;
  unsigned seed = 1;
};

/// Prints the usage to stderr.
void usage();

/// The options of `argv` (roslaunch's __name:= and __log:= arguments skipped). nullopt after
/// the reason went to stderr: the usage for an unknown or incomplete command line, an
/// EMULATOR_ARG line for a value that is not a number or a recording for the nav350; the
/// caller exits with 2.
std::optional<Options> parseOptions(int argc, const char* const* argv);

}  // namespace nav_hil::emulator
