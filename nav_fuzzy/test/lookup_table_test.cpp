#include "nav_fuzzy/lookup_table.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <iostream>

#include "shipped_table.h"

namespace nav_fuzzy {
namespace {

class LookupTableTest : public ::testing::Test {
 protected:
  FuzzyEngine* engine_ = &testing::shippedEngine();
  const LookupTable* table_ = &testing::shippedTable();
};

TEST_F(LookupTableTest, MatchesDirectInferenceWithinOnePercent) {
  // A dense grid off the table's nodes (steps 0.13 deg and 0.0037 m), over the ranges.
  const auto& r = engine_->ranges();
  const double range = 1.0;  // output range of S_L and S_R in the FLL
  double worst = 0.0, worst_t = 0, worst_d = 0;
  int n = 0;
  for (double t = r.theta_min_deg; t <= r.theta_max_deg; t += 0.13) {
    for (double d = r.distance_min_m; d <= r.distance_max_m; d += 0.0037) {
      const auto a = table_->lookup(t, d);
      const auto b = engine_->infer(t, d);
      const double e = std::max(std::abs(a.left - b.left), std::abs(a.right - b.right));
      if (e > worst) {
        worst = e;
        worst_t = t;
        worst_d = d;
      }
      ++n;
    }
  }
  std::cout << n << " points, worst |table - fuzzylite| = " << worst << " at theta_E " << worst_t
            << " deg, D_G " << worst_d << " m" << std::endl;
  EXPECT_LE(worst, 0.01 * range);
  // The nodes themselves are exact.
  const auto node = table_->at(10, 20);
  const auto direct = engine_->infer(table_->thetaAt(10), table_->distanceAt(20));
  EXPECT_NEAR(node.left, direct.left, 1e-12);
}

TEST_F(LookupTableTest, MirrorSymmetry) {
  // Table 1 is symmetric: S_L(theta, D) = S_R(-theta, D).
  for (double t = -90.0; t <= 90.0; t += 1.7) {
    for (double d = 0.0; d <= 1.0; d += 0.033) {
      const auto a = table_->lookup(t, d);
      const auto b = table_->lookup(-t, d);
      ASSERT_NEAR(a.left, b.right, 1e-9) << t << " " << d;
    }
  }
}

TEST_F(LookupTableTest, SpeedNeverFallsWithDistanceGoingStraight) {
  double previous = 0.0;
  for (double d = 0.0; d <= 1.0; d += 0.005) {
    const auto v = table_->lookup(0.0, d);
    EXPECT_NEAR(v.left, v.right, 1e-12);
    EXPECT_GE(v.left, previous - 1e-12) << "at D_G " << d;
    previous = v.left;
  }
  // Full speed is ZE/F.
  EXPECT_NEAR(table_->lookup(0.0, 1.0).left, table_->maxValue(), 1e-12);
}

TEST_F(LookupTableTest, TurnsTowardsTheError) {
  // Positive theta_E (paper: target to the right): left wheel faster.
  const auto right_turn = table_->lookup(20.0, 0.1);
  EXPECT_GT(right_turn.left, right_turn.right);
  const auto left_turn = table_->lookup(-20.0, 0.8);
  EXPECT_LT(left_turn.left, left_turn.right);
  EXPECT_THROW(LookupTable::compile(*engine_, 0), FllError);
}

TEST_F(LookupTableTest, WritesTheControlSurfacesAsPng) {
  // S_L and S_R over theta_E (x, -90 .. 90 deg) x D_G (y, 0 at the bottom .. 1 m), side by
  // side; 0 black, maximum white. An artifact for people, not an assertion of looks.
  const int w = table_->columns(), h = table_->rows();
  cv::Mat image(h, 2 * w + 10, CV_8UC1, cv::Scalar(128));
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const auto v = table_->at(i, j);
      image.at<uint8_t>(h - 1 - j, i) = static_cast<uint8_t>(255.0 * v.left / table_->maxValue());
      image.at<uint8_t>(h - 1 - j, w + 10 + i) =
          static_cast<uint8_t>(255.0 * v.right / table_->maxValue());
    }
  }
  cv::Mat big;
  cv::resize(image, big, cv::Size(), 2.0, 4.0, cv::INTER_NEAREST);
  cv::Mat color;
  cv::applyColorMap(big, color, cv::COLORMAP_VIRIDIS);
  const std::string path = std::string(NAV_FUZZY_ARTIFACT_DIR) + "/control_surfaces.png";
  ASSERT_TRUE(cv::imwrite(path, color)) << path;
  std::cout << "wrote " << path << std::endl;
  EXPECT_FALSE(cv::imread(path).empty());
}

}  // namespace
}  // namespace nav_fuzzy
