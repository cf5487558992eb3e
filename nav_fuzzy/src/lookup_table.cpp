#include "nav_fuzzy/lookup_table.h"

#include <cmath>

namespace nav_fuzzy {

TableAxis::TableAxis(std::vector<double> breakpoints, int cells_per_piece)
    : breaks_(std::move(breakpoints)), cells_(cells_per_piece) {
  std::sort(breaks_.begin(), breaks_.end());
  breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
  if (breaks_.size() < 2 || cells_ < 1)
    throw FllError("a table axis needs 2 breakpoints and 1 cell");
  inv_width_.clear();
  for (size_t k = 0; k + 1 < breaks_.size(); ++k)
    inv_width_.push_back(1.0 / (breaks_[k + 1] - breaks_[k]));
}

double TableAxis::valueAt(int i) const {
  const int k = std::min(i / cells_, static_cast<int>(breaks_.size()) - 2);
  const double f = static_cast<double>(i - k * cells_) / cells_;
  return breaks_[static_cast<size_t>(k)] +
         f * (breaks_[static_cast<size_t>(k) + 1] - breaks_[static_cast<size_t>(k)]);
}

LookupTable LookupTable::compile(FuzzyEngine& engine, int cells_per_piece) {
  if (cells_per_piece < 1) throw FllError("look-up table: cells per piece must be >= 1");
  LookupTable t;
  t.theta_ = TableAxis(engine.thetaBreakpoints(), cells_per_piece);
  t.distance_ = TableAxis(engine.distanceBreakpoints(), cells_per_piece);
  t.cols_ = t.theta_.nodes();
  t.rows_ = t.distance_.nodes();
  t.values_.resize(2 * static_cast<size_t>(t.cols_) * t.rows_);
  for (int j = 0; j < t.rows_; ++j) {
    for (int i = 0; i < t.cols_; ++i) {
      const auto out = engine.infer(t.theta_.valueAt(i), t.distance_.valueAt(j));
      double* cell = &t.values_[2 * (static_cast<size_t>(j) * t.cols_ + i)];
      cell[0] = out.left;
      cell[1] = out.right;
      t.max_value_ = std::max({t.max_value_, out.left, out.right});
    }
  }
  return t;
}

}  // namespace nav_fuzzy
