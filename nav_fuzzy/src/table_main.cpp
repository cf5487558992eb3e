// rosrun nav_fuzzy table [--fll F] [--cells N] --csv
//
// Prints the look-up table the controller uses, one row per grid node:
// theta_e,d_g,s_l,s_r in the FLL file's own units (deg, m, fractions of the maximum
// wheel speed before scaling). N (default 40, as the controller) is the number of grid
// cells between consecutive membership breakpoints (nav_fuzzy/lookup_table.h). No ROS
// master needed. Errors: one line on stderr, exit 1 (2 for bad arguments).
#include <cstdio>
#include <iostream>
#include <string>

#include "nav_fuzzy/lookup_table.h"

#ifndef NAV_FUZZY_DEFAULT_FLL
#define NAV_FUZZY_DEFAULT_FLL ""
#endif

int main(int argc, char** argv) {
  std::string fll = NAV_FUZZY_DEFAULT_FLL;
  int cells = 40;
  bool csv = false;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--fll" && i + 1 < argc) {
        fll = argv[++i];
      } else if (arg == "--cells" && i + 1 < argc) {
        const std::string value = argv[++i];
        size_t used = 0;
        try {
          cells = std::stoi(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != value.size() || cells < 1) {
          std::cerr << "table: --cells needs a whole number >= 1, got '" << value << "'"
                    << std::endl;
          return 2;
        }
      } else if (arg == "--csv") {
        csv = true;
      } else {
        std::cerr << "table: unknown argument '" << arg
                  << "' (usage: table [--fll F] [--cells N] --csv)" << std::endl;
        return 2;
      }
    }
    if (!csv) {
      std::cerr << "table: --csv is required (the only output format)" << std::endl;
      return 2;
    }
    nav_fuzzy::FuzzyEngine engine(fll);
    const auto table = nav_fuzzy::LookupTable::compile(engine, cells);
    std::printf("theta_e,d_g,s_l,s_r\n");
    for (int j = 0; j < table.rows(); ++j) {
      for (int i = 0; i < table.columns(); ++i) {
        const auto v = table.at(i, j);
        std::printf("%.6g,%.6g,%.9g,%.9g\n", table.thetaAt(i), table.distanceAt(j), v.left,
                    v.right);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "table: FUZZY_BAD_FLL: " << e.what() << std::endl;
    return 1;
  }
}
