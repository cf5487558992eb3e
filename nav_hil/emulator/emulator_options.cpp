// sick_emulator's command line parser: every option takes one value; errors go to stderr.
#include "emulator_options.h"

#include <cstdio>
#include <exception>

namespace nav_hil::emulator {

void usage() {
  std::fprintf(stderr,
               "usage: sick_emulator --device nav200|nav350|lms291 --link PATH\n"
               "       (--world W.yaml [--truth-lcm URL [--truth-channel NAME]]\n"
               "        | --recording FILE [--loop 1])\n"
               "       [--corrupt P] [--truncate P] [--bad-checksum P] [--noise P]\n"
               "       [--vanish-at S] [--vanish-for S] [--seed N] [--duration-s S]\n");
}

std::optional<Options> parseOptions(int argc, const char* const* argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("__", 0) == 0) continue;  // roslaunch's __name:= and __log:=
    if (i + 1 >= argc) {
      usage();
      return std::nullopt;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--device")
        o.device = v;
      else if (a == "--link")
        o.link = v;
      else if (a == "--world")
        o.world = v;
      else if (a == "--truth-lcm")
        o.truth_lcm = v;
      else if (a == "--truth-channel")
        o.truth_channel = v;
      else if (a == "--recording")
        o.recording = v;
      else if (a == "--loop")
        o.loop = std::stoi(v) != 0;
      else if (a == "--corrupt")
        o.corrupt = std::stod(v);
      else if (a == "--truncate")
        o.truncate = std::stod(v);
      else if (a == "--bad-checksum")
        o.bad_checksum = std::stod(v);
      else if (a == "--noise")
        o.noise = std::stod(v);
      else if (a == "--vanish-at")
        o.vanish_at_s = std::stod(v);
      else if (a == "--vanish-for")
        o.vanish_for_s = std::stod(v);
      else if (a == "--seed")
        o.seed = static_cast<unsigned>(std::stoul(v));
      else if (a == "--duration-s")
        o.duration_s = std::stod(v);
      else {
        usage();
        return std::nullopt;
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "sick_emulator: EMULATOR_ARG: %s: '%s' is not a number\n", a.c_str(),
                   v.c_str());
      return std::nullopt;
    }
  }
  if ((o.device != "nav200" && o.device != "nav350" && o.device != "lms291") || o.link.empty() ||
      o.world.empty() == o.recording.empty()) {
    usage();
    return std::nullopt;
  }
  if (!o.truth_lcm.empty() && o.world.empty()) {
    std::fprintf(stderr, "sick_emulator: EMULATOR_ARG: --truth-lcm needs --world\n");
    return std::nullopt;
  }
  if (o.device == "nav350" && !o.recording.empty()) {
    std::fprintf(stderr, "sick_emulator: EMULATOR_ARG: recordings are for nav200 and lms291\n");
    return std::nullopt;
  }
  return o;
}

}  // namespace nav_hil::emulator
