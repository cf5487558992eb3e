// The controller's look-up table (the paper: "the final output is determined using the
// look-up table which is stored in the database in advance"): the fuzzy surfaces S_L and
// S_R sampled on a theta_E x D_G grid, read with bilinear interpolation.
//
// The grid is uniform between consecutive breakpoints of the membership functions (the
// vertices of every term, as the FLL gives them), with the same number of cells in every
// piece: fine where the terms are narrow (near theta_E = 0, D_G = 0) and coarse on the
// shoulders where the surfaces are flat. Mamdani min inference puts kinks in the surfaces
// near those breakpoints, so that is where the samples are needed.
#pragma once

#include <algorithm>
#include <vector>

#include "nav_fuzzy/fuzzy_engine.h"

namespace nav_fuzzy {

/// One table axis: breakpoints b_0 < ... < b_P, `cells` grid cells in each piece.
class TableAxis {
 public:
  TableAxis() = default;
  TableAxis(std::vector<double> breakpoints, int cells_per_piece);

  /// Grid coordinate of x (clamped to [b_0, b_P]): node index plus fraction.
  double toGrid(double x) const {
    x = std::clamp(x, breaks_.front(), breaks_.back());
    size_t k = 0;
    while (k + 2 < breaks_.size() && x > breaks_[k + 1]) ++k;
    return (static_cast<double>(k) + (x - breaks_[k]) * inv_width_[k]) * cells_;
  }
  /// The input value at node i.
  double valueAt(int i) const;
  int nodes() const { return static_cast<int>(breaks_.size() - 1) * cells_ + 1; }
  const std::vector<double>& breakpoints() const { return breaks_; }

 private:
  std::vector<double> breaks_{0.0, 1.0};
  std::vector<double> inv_width_{1.0};
  int cells_ = 1;
};

class LookupTable {
 public:
  /// Samples `engine` with `cells_per_piece` grid cells between consecutive breakpoints
  /// of its membership functions. Throws FllError for cells_per_piece < 1.
  static LookupTable compile(FuzzyEngine& engine, int cells_per_piece);

  /// Bilinear interpolation; inputs are clamped to the ranges (as the FLL's lock-range).
  WheelFractions lookup(double theta_e_deg, double d_g_m) const {
    const double u = theta_.toGrid(theta_e_deg);
    const double v = distance_.toGrid(d_g_m);
    const int i = std::min(static_cast<int>(u), cols_ - 2);
    const int j = std::min(static_cast<int>(v), rows_ - 2);
    const double fu = u - i;
    const double fv = v - j;
    const double* a = &values_[2 * (static_cast<size_t>(j) * cols_ + i)];
    const double* b = a + 2 * static_cast<size_t>(cols_);
    const double w00 = (1 - fu) * (1 - fv), w10 = fu * (1 - fv), w01 = (1 - fu) * fv, w11 = fu * fv;
    return {w00 * a[0] + w10 * a[2] + w01 * b[0] + w11 * b[2],
            w00 * a[1] + w10 * a[3] + w01 * b[1] + w11 * b[3]};
  }

  int columns() const { return cols_; }  ///< theta_E nodes
  int rows() const { return rows_; }     ///< D_G nodes
  double thetaAt(int i) const { return theta_.valueAt(i); }
  double distanceAt(int j) const { return distance_.valueAt(j); }
  WheelFractions at(int i, int j) const {
    const double* a = &values_[2 * (static_cast<size_t>(j) * cols_ + i)];
    return {a[0], a[1]};
  }
  /// Largest value of either output over the table (full speed after scaling).
  double maxValue() const { return max_value_; }

 private:
  TableAxis theta_, distance_;
  int cols_ = 0, rows_ = 0;
  double max_value_ = 0;
  std::vector<double> values_;  ///< (S_L, S_R) per node, row-major by D_G
};

}  // namespace nav_fuzzy
