// slam::eval::paired_difference on hand-made numbers whose answers are worked out here.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "activemap/slam/eval/paired_difference.hpp"

using activemap::slam::eval::paired_difference;

TEST(PairedDifference, MeanStandardErrorRatioAndWinsOfKnownDifferences) {
  // Differences 0.10, -0.02, 0.04, 0.08: mean 0.05, deviations 0.05 -0.07 -0.01 0.03,
  // sum of squares 0.0084, sd sqrt(0.0084 / 3) = 0.052915, se = sd / 2 = 0.026458.
  const auto p = paired_difference({0.90, 0.80, 0.75, 0.60}, {0.80, 0.82, 0.71, 0.52}, true);
  EXPECT_EQ(p.n, 4);
  EXPECT_NEAR(p.mean, 0.05, 1e-12);
  EXPECT_NEAR(p.se, std::sqrt(0.0084 / 3.0) / 2.0, 1e-12);
  EXPECT_NEAR(p.ratio, 0.05 / (std::sqrt(0.0084 / 3.0) / 2.0), 1e-9);
  EXPECT_EQ(p.first_better, 3);
}

TEST(PairedDifference, LowerIsBetterCountsTheNegativeDifferencesAndTiesCountForNeither) {
  // CDE (cm): differences -0.1, 0, +0.3: one better, one tie, one worse.
  const auto p = paired_difference({0.2, 0.5, 0.6}, {0.3, 0.5, 0.3}, false);
  EXPECT_EQ(p.first_better, 1);
  EXPECT_NEAR(p.mean, 0.2 / 3.0, 1e-12);
  const auto q = paired_difference({0.2, 0.5, 0.6}, {0.3, 0.5, 0.3}, true);
  EXPECT_EQ(q.first_better, 1);  // the +0.3
}

TEST(PairedDifference, OneRunHasNoStandardErrorAndConstantDifferencesAnInfiniteRatio) {
  const auto one = paired_difference({0.7}, {0.5}, true);
  EXPECT_EQ(one.n, 1);
  EXPECT_NEAR(one.mean, 0.2, 1e-12);
  EXPECT_EQ(one.se, 0.0);
  EXPECT_TRUE(std::isinf(one.ratio) && one.ratio > 0);
  const auto same = paired_difference({0.5, 0.5}, {0.5, 0.5}, true);
  EXPECT_EQ(same.ratio, 0.0);
  EXPECT_EQ(same.first_better, 0);
  EXPECT_EQ(paired_difference({}, {}, true).n, 0);
  EXPECT_THROW(paired_difference({1.0, 2.0}, {1.0}, true), std::invalid_argument);
}
