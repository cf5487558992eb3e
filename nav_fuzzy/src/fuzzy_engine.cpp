#include "nav_fuzzy/fuzzy_engine.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

namespace nav_fuzzy {
namespace {

/// fuzzylite's messages span lines ("... {at ::fromFile() [line:31]}"): keep the first.
std::string oneLine(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

std::string normalized(const std::string& text) {
  std::istringstream in(text);
  std::string word, out;
  while (in >> word) out += (out.empty() ? "" : " ") + word;
  return out;
}

template <typename Variable>
void checkTerms(const Variable* v, const std::vector<std::string>& names,
                const std::string& where) {
  std::set<std::string> have;
  for (std::size_t i = 0; i < v->numberOfTerms(); ++i) have.insert(v->getTerm(i)->getName());
  const std::set<std::string> want(names.begin(), names.end());
  if (have != want) {
    std::string list;
    for (const auto& n : names) list += " " + n;
    throw FllError(where + ": variable " + v->getName() + " must have exactly the terms" + list);
  }
}

std::vector<double> breakpointsOf(const fl::InputVariable* v) {
  std::vector<double> out{v->getMinimum(), v->getMaximum()};
  for (std::size_t i = 0; i < v->numberOfTerms(); ++i) {
    std::istringstream params(v->getTerm(i)->parameters());
    double x = 0.0;
    while (params >> x) {
      if (x > v->getMinimum() && x < v->getMaximum()) out.push_back(x);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

std::vector<double> FuzzyEngine::thetaBreakpoints() const { return breakpointsOf(theta_); }
std::vector<double> FuzzyEngine::distanceBreakpoints() const { return breakpointsOf(distance_); }

FuzzyEngine::FuzzyEngine(const std::string& fll_path) : path_(fll_path) {
  // fuzzylite logs parse problems to stdout (a CSV consumer would read them as data);
  // every problem is reported through FllError instead.
  fl::fuzzylite::setLogging(false);
  try {
    engine_.reset(fl::FllImporter().fromFile(fll_path));
  } catch (const std::exception& e) {
    throw FllError(fll_path + ": cannot load: " + oneLine(e.what()));
  }
  if (!engine_) throw FllError(fll_path + ": cannot load");
  std::string status;
  if (!engine_->isReady(&status)) throw FllError(fll_path + ": engine not ready: " + status);

  // (1) Variables and terms named as in the paper.
  theta_ = engine_->hasInputVariable("theta_E") ? engine_->getInputVariable("theta_E") : nullptr;
  distance_ = engine_->hasInputVariable("D_G") ? engine_->getInputVariable("D_G") : nullptr;
  left_ = engine_->hasOutputVariable("S_L") ? engine_->getOutputVariable("S_L") : nullptr;
  right_ = engine_->hasOutputVariable("S_R") ? engine_->getOutputVariable("S_R") : nullptr;
  if (!theta_ || !distance_ || !left_ || !right_ || engine_->numberOfInputVariables() != 2 ||
      engine_->numberOfOutputVariables() != 2) {
    throw FllError(fll_path + ": needs exactly the inputs theta_E, D_G and the outputs S_L, S_R");
  }
  checkTerms(theta_, {"NB", "NM", "NS", "ZE", "PS", "PM", "PB"}, fll_path);
  checkTerms(distance_, {"N", "M", "F"}, fll_path);
  checkTerms(left_, {"L", "M", "H"}, fll_path);
  checkTerms(right_, {"L", "M", "H"}, fll_path);

  // (2) Mamdani min/max with centroid defuzzification.
  for (auto* out : {left_, right_}) {
    if (!dynamic_cast<const fl::Centroid*>(out->getDefuzzifier())) {
      throw FllError(fll_path + ": " + out->getName() + " must use the Centroid defuzzifier");
    }
    if (!dynamic_cast<const fl::Maximum*>(out->fuzzyOutput()->getAggregation())) {
      throw FllError(fll_path + ": " + out->getName() + " must aggregate with Maximum");
    }
  }
  if (engine_->numberOfRuleBlocks() != 1) throw FllError(fll_path + ": needs one rule block");
  const fl::RuleBlock* block = engine_->getRuleBlock(0);
  if (!dynamic_cast<const fl::Minimum*>(block->getConjunction()) ||
      !dynamic_cast<const fl::Minimum*>(block->getImplication())) {
    throw FllError(fll_path + ": the rule block must use Minimum conjunction and implication");
  }

  // (3) Rules: whatever the file says (the FLL is the only copy of the rule base; the
  //     shipped one is Table 1, which fuzzy_engine_test checks cell by cell).
  if (block->numberOfRules() == 0) throw FllError(fll_path + ": the rule block has no rules");
  for (std::size_t i = 0; i < block->numberOfRules(); ++i) {
    const fl::Rule* rule = block->getRule(i);
    if (!rule->isLoaded()) {
      throw FllError(fll_path + ": rule '" + normalized(rule->getText()) + "' does not load");
    }
    rules_.push_back(normalized(rule->getText()));
  }
  if (!theta_->isLockValueInRange() || !distance_->isLockValueInRange()) {
    throw FllError(fll_path + ": inputs theta_E and D_G need 'lock-range: true'");
  }
  ranges_ = {theta_->getMinimum(), theta_->getMaximum(), distance_->getMinimum(),
             distance_->getMaximum()};
  // (4) No input may leave the outputs undefined: sample the whole input space.
  for (int i = 0; i <= 180; ++i) {
    for (int j = 0; j <= 60; ++j) {
      const double t =
          ranges_.theta_min_deg + (ranges_.theta_max_deg - ranges_.theta_min_deg) * i / 180.0;
      const double d =
          ranges_.distance_min_m + (ranges_.distance_max_m - ranges_.distance_min_m) * j / 60.0;
      const auto out = infer(t, d);
      if (!std::isfinite(out.left) || !std::isfinite(out.right)) {
        std::ostringstream msg;
        msg << fll_path << ": no rule fires at theta_E = " << t << ", D_G = " << d
            << " (use shoulders at the ends of each range)";
        throw FllError(msg.str());
      }
    }
  }
}

FuzzyEngine::~FuzzyEngine() = default;

WheelFractions FuzzyEngine::infer(double theta_e_deg, double d_g_m) {
  theta_->setValue(theta_e_deg);
  distance_->setValue(d_g_m);
  engine_->process();
  return {left_->getValue(), right_->getValue()};
}

}  // namespace nav_fuzzy
