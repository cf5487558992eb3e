// The shipped FLL and its look-up table (40 cells per piece, as the controller uses),
// built once per test binary: compiling the table takes about half a second.
#pragma once

#include <memory>
#include <string>

#include "nav_fuzzy/lookup_table.h"

namespace nav_fuzzy::testing {

inline FuzzyEngine& shippedEngine() {
  static FuzzyEngine engine(std::string(NAV_FUZZY_FLL_DIR) + "/paper_controller.fll");
  return engine;
}

inline const LookupTable& shippedTable() {
  static const LookupTable kTable = LookupTable::compile(shippedEngine(), 40);
  return kTable;
}

}  // namespace nav_fuzzy::testing
