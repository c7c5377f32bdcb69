#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "activemap/slam/completeness/completeness_map.hpp"

using activemap::slam::completeness::cell_entropy;

TEST(CellEntropy, KnownValuesInNats) {
  EXPECT_NEAR(cell_entropy(0.5), std::numbers::ln2, 1e-12);
  EXPECT_NEAR(cell_entropy(0.1), 0.325083, 1e-6);
  EXPECT_NEAR(cell_entropy(0.9), 0.325083, 1e-6);  // symmetric
  EXPECT_EQ(cell_entropy(0.0), 0.0);
  EXPECT_EQ(cell_entropy(1.0), 0.0);
}

TEST(CellEntropy, OutOfRangeAndNaNGiveZero) {
  EXPECT_EQ(cell_entropy(-0.1), 0.0);
  EXPECT_EQ(cell_entropy(1.5), 0.0);
  EXPECT_EQ(cell_entropy(std::numeric_limits<double>::quiet_NaN()), 0.0);
}
