// The paper's fuzzy logic controller (section III.C, Table 1) loaded from an FLL file with
// fuzzylite, checked against the paper, and evaluated directly (the slow path: used to
// compile the look-up table and to test it).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fl {
class Engine;
class InputVariable;
class OutputVariable;
}  // namespace fl

namespace nav_fuzzy {

/// Thrown for an FLL file that cannot be used; what() says why (file, variable, rule).
class FllError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Left and right wheel speeds in the FLL's output units (fractions of the maximum).
struct WheelFractions {
  double left = 0.0;
  double right = 0.0;
};

/// Input ranges of the controller, in the FLL's units.
struct InputRanges {
  double theta_min_deg = 0.0, theta_max_deg = 0.0;
  double distance_min_m = 0.0, distance_max_m = 0.0;
};

class FuzzyEngine {
 public:
  /// Loads and checks an FLL file: inputs theta_E (NB NM NS ZE PS PM PB) and D_G (N M F),
  /// outputs S_L and S_R (L M H), one rule block with Minimum conjunction and implication,
  /// Maximum aggregation, Centroid defuzzification, rules that load, and some rule firing
  /// everywhere in the input ranges. The rules are the file's: the FLL is the only copy of
  /// the rule base (the shipped paper_controller.fll is Table 1), so editing a rule needs
  /// no rebuild.
  explicit FuzzyEngine(const std::string& fll_path);
  ~FuzzyEngine();
  FuzzyEngine(const FuzzyEngine&) = delete;
  FuzzyEngine& operator=(const FuzzyEngine&) = delete;

  /// Mamdani inference for one input pair (theta_E in the paper's sign, deg; D_G in m).
  /// Inputs outside the ranges are clamped (lock-range). Not thread-safe.
  WheelFractions infer(double theta_e_deg, double d_g_m);

  const InputRanges& ranges() const { return ranges_; }
  /// The range ends and every term parameter inside the range, sorted: the vertices of
  /// the piecewise-linear membership functions (where the surfaces bend).
  std::vector<double> thetaBreakpoints() const;
  std::vector<double> distanceBreakpoints() const;
  const std::string& path() const { return path_; }
  /// The rule block's rules as loaded, whitespace collapsed, in the file's order.
  const std::vector<std::string>& rules() const { return rules_; }

 private:
  std::string path_;
  std::unique_ptr<fl::Engine> engine_;
  fl::InputVariable* theta_ = nullptr;
  fl::InputVariable* distance_ = nullptr;
  fl::OutputVariable* left_ = nullptr;
  fl::OutputVariable* right_ = nullptr;
  InputRanges ranges_;
  std::vector<std::string> rules_;
};

}  // namespace nav_fuzzy
