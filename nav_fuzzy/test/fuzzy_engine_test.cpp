#include "nav_fuzzy/fuzzy_engine.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace nav_fuzzy {
namespace {

std::string shipped() { return std::string(NAV_FUZZY_FLL_DIR) + "/paper_controller.fll"; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Writes the shipped FLL with `from` replaced by `to` and expects loading it to fail
/// with a message containing `needle`.
void expectRejected(const std::string& from, const std::string& to, const std::string& needle) {
  std::string text = readFile(shipped());
  const auto pos = text.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  const std::string path = ::testing::TempDir() + "/broken.fll";
  std::ofstream(path) << text;
  try {
    FuzzyEngine engine(path);
    FAIL() << "accepted an FLL with '" << from << "' -> '" << to << "'";
  } catch (const FllError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(FuzzyEngine, LoadsTheShippedControllerAndFollowsTable1) {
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

TEST(FuzzyEngine, RejectsFilesThatAreNotThePapersController) {
  expectRejected("rule: if theta_E is PB and D_G is N then S_L is H and S_R is L",
                 "rule: if theta_E is PB and D_G is N then S_L is H and S_R is M",
                 "missing rule 'if theta_E is PB and D_G is N then S_L is H and S_R is L'");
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
