#include "nav_fuzzy/fuzzy_engine.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace nav_fuzzy {
namespace {

std::string shipped() { return std::string(NAV_FUZZY_FLL_DIR) + "/paper_controller.fll"; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The shipped FLL with `from` replaced by `to`, written to a temporary file; its path.
std::string editedCopy(const std::string& from, const std::string& to, const std::string& name) {
  std::string text = readFile(shipped());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  std::string path = ::testing::TempDir() + "/" + name + ".fll";
  std::ofstream(path) << text;
  return path;
}

/// Table 1 of the paper (../shared/SPEC.md), as printed: rows theta_E PB .. NB, columns
/// D_G N, M, F; each cell S_L then S_R.
const std::array<const char*, 7> kThetaTerms = {"PB", "PM", "PS", "ZE", "NS", "NM", "NB"};
const std::array<const char*, 3> kDistanceTerms = {"N", "M", "F"};
const std::array<std::array<const char*, 3>, 7> kTable1 = {{
    {"H L", "H L", "M L"},  // PB
    {"M L", "M L", "H M"},  // PM
    {"M L", "M L", "M M"},  // PS
    {"L L", "M M", "H H"},  // ZE
    {"L M", "L M", "M M"},  // NS
    {"L M", "L M", "M H"},  // NM
    {"L H", "L H", "L M"},  // NB
}};

/// Every cell where the engine's rule base differs from Table 1, as "theta/D: want X, has Y"
/// (a cell with no rule, or with more than one, counts as different).
std::vector<std::string> table1Differences(const FuzzyEngine& engine) {
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> cells;
  std::vector<std::string> out;
  for (const auto& rule : engine.rules()) {
    // "if theta_E is X and D_G is Y then S_L is A and S_R is B": 16 words, X Y A B at
    // 3, 7, 11, 15. (No std::regex: GCC 12 warns inside it under -fsanitize=address.)
    std::istringstream in(rule);
    std::vector<std::string> w;
    for (std::string word; in >> word;) w.push_back(word);
    const std::vector<std::string> form = {"if",   "theta_E", "is", "", "and", "D_G", "is", "",
                                           "then", "S_L",     "is", "", "and", "S_R", "is", ""};
    bool ok = w.size() == form.size();
    for (size_t k = 0; ok && k < form.size(); ++k) ok = form[k].empty() || w[k] == form[k];
    if (!ok) {
      out.push_back("not a Table 1 rule: " + rule);
      continue;
    }
    cells[{w[3], w[7]}].push_back(w[11] + " " + w[15]);
  }
  for (size_t i = 0; i < kThetaTerms.size(); ++i) {
    for (size_t j = 0; j < kDistanceTerms.size(); ++j) {
      const auto& have = cells[{kThetaTerms[i], kDistanceTerms[j]}];
      if (have.size() != 1 || have[0] != kTable1[i][j]) {
        std::string list;
        for (const auto& h : have) list += (list.empty() ? "" : ", ") + h;
        out.push_back(std::string(kThetaTerms[i]) + "/" + kDistanceTerms[j] + ": want " +
                      kTable1[i][j] + ", has " + (list.empty() ? "no rule" : list));
      }
    }
  }
  if (engine.rules().size() != 21) {
    out.push_back(std::to_string(engine.rules().size()) + " rules, Table 1 has 21");
  }
  return out;
}

TEST(FuzzyEngine, TheShippedRuleBaseIsTable1CellByCell) {
  FuzzyEngine engine(shipped());
  const auto diff = table1Differences(engine);
  for (const auto& d : diff) ADD_FAILURE() << shipped() << ": " << d;
  EXPECT_EQ(engine.rules().size(), 21U);
}

TEST(FuzzyEngine, AnEditedRuleLoadsWithoutRebuildAndTheTable1CheckNamesIt) {
  // PB, N: H L -> H M. The engine takes the file's rules (no copy in the code) ...
  const std::string path =
      editedCopy("rule: if theta_E is PB and D_G is N then S_L is H and S_R is L",
                 "rule: if theta_E is PB and D_G is N then S_L is H and S_R is M", "edited");
  FuzzyEngine edited(path);
  FuzzyEngine paper(shipped());
  // ... and infers by them: at the pure PB/N cell S_R is now M (1/2), not L (1/6).
  EXPECT_NEAR(paper.infer(90.0, 0.0).right, 1.0 / 6.0, 5e-3);
  EXPECT_NEAR(edited.infer(90.0, 0.0).right, 0.5, 5e-3);
  // The Table 1 check catches the change, and only it.
  const auto diff = table1Differences(edited);
  ASSERT_EQ(diff.size(), 1U);
  EXPECT_EQ(diff[0], "PB/N: want H L, has H M");
  std::remove(path.c_str());
}

/// Writes the shipped FLL with `from` replaced by `to` and expects loading it to fail
/// with a message containing `needle`.
void expectRejected(const std::string& from, const std::string& to, const std::string& needle) {
  const std::string path = editedCopy(from, to, "broken");
  try {
    FuzzyEngine engine(path);
    FAIL() << "accepted an FLL with '" << from << "' -> '" << to << "'";
  } catch (const FllError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(FuzzyEngine, LoadsTheShippedControllerAndInfersTable1sPureCells) {
  FuzzyEngine engine(shipped());
  EXPECT_DOUBLE_EQ(engine.ranges().theta_min_deg, -90.0);
  EXPECT_DOUBLE_EQ(engine.ranges().distance_max_m, 1.0);
  // Pure cells of Table 1 (one rule fires fully): centroids of the single output terms.
  // L = Ramp(0.5, 0) has its centroid at 1/6, M = Triangle(0, .5, 1) at 1/2, H at 5/6.
  const double L = 1.0 / 6.0, M = 0.5, H = 5.0 / 6.0, tol = 5e-3;
  const auto zf = engine.infer(0.0, 1.0);  // ZE, F: H H
  EXPECT_NEAR(zf.left, H, tol);
  EXPECT_NEAR(zf.right, H, tol);
  const auto zn = engine.infer(0.0, 0.0);  // ZE, N: L L
  EXPECT_NEAR(zn.left, L, tol);
  EXPECT_NEAR(zn.right, L, tol);
  const auto pbn = engine.infer(90.0, 0.0);  // PB, N: H L (turn right)
  EXPECT_NEAR(pbn.left, H, tol);
  EXPECT_NEAR(pbn.right, L, tol);
  const auto pbf = engine.infer(12.0, 1.0);  // PB, F: M L
  EXPECT_NEAR(pbf.left, M, tol);
  EXPECT_NEAR(pbf.right, L, tol);
  const auto nbf = engine.infer(-90.0, 1.0);  // NB, F: L M
  EXPECT_NEAR(nbf.left, L, tol);
  EXPECT_NEAR(nbf.right, M, tol);
  const auto psm = engine.infer(4.0, 0.08);  // PS and PM, M: both M L
  EXPECT_NEAR(psm.left, M, tol);
  EXPECT_NEAR(psm.right, L, tol);
  // Outside the ranges: clamped (lock-range), never NaN.
  const auto far = engine.infer(400.0, 50.0);
  EXPECT_NEAR(far.left, engine.infer(90.0, 1.0).left, 1e-12);
}

TEST(FuzzyEngine, RejectsFilesThatAreNotAControllerOfThePapersShape) {
  expectRejected("rule: if theta_E is PB and D_G is N then S_L is H and S_R is L",
                 "rule: if theta_E is PB and D_G is N then S_L is H and S_R is XL",
                 "does not load");
  expectRejected("term: ZE Triangle", "term: ZZ Triangle", "theta_E must have exactly the terms");
  expectRejected("InputVariable: D_G", "InputVariable: Distance", "needs exactly the inputs");
  expectRejected("defuzzifier: Centroid 200\n  default: nan\n  lock-previous: false\n  term: L",
                 "defuzzifier: Bisector 200\n  default: nan\n  lock-previous: false\n  term: L",
                 "Centroid");
  expectRejected("conjunction: Minimum", "conjunction: AlgebraicProduct", "Minimum conjunction");
  // A range end with no shoulder: no rule fires there.
  expectRejected("term: PB Ramp 4.000 12.000", "term: PB Triangle 4.000 12.000 30.000",
                 "no rule fires");
  EXPECT_THROW(FuzzyEngine("/nonexistent.fll"), FllError);
}

}  // namespace
}  // namespace nav_fuzzy
