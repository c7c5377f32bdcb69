#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "activemap/slam/eval/hungarian.hpp"

using activemap::slam::eval::assignment_cost;
using activemap::slam::eval::hungarian_assignment;

TEST(Hungarian, KnownOptimumSquare) {
  // Classic 4x4 example; optimum 140 (by enumeration of all 24 permutations).
  Eigen::MatrixXd c(4, 4);
  c << 82, 83, 69, 92,  //
      77, 37, 49, 92,   //
      11, 69, 5, 86,    //
      8, 9, 98, 23;
  const auto a = hungarian_assignment(c);
  EXPECT_DOUBLE_EQ(assignment_cost(c, a), 140.0);
  EXPECT_EQ(a, (std::vector<int>{2, 1, 0, 3}));
}

TEST(Hungarian, BruteForceOnRandomMatrices) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::MatrixXd c(5, 5);
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) c(i, j) = u(rng);
    std::vector<int> perm{0, 1, 2, 3, 4};
    double best = std::numeric_limits<double>::infinity();
    do {
      best = std::min(best, assignment_cost(c, perm));
    } while (std::next_permutation(perm.begin(), perm.end()));
    EXPECT_NEAR(assignment_cost(c, hungarian_assignment(c)), best, 1e-9);
  }
}

TEST(Hungarian, RectangularAndForbidden) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd wide(2, 3);
  wide << 5, 1, 9,  //
      1, 2, 9;
  EXPECT_EQ(hungarian_assignment(wide), (std::vector<int>{1, 0}));
  Eigen::MatrixXd tall = wide.transpose();  // 3 x 2
  EXPECT_EQ(hungarian_assignment(tall), (std::vector<int>{1, 0, -1}));
  // Row 1 may only take column 0: the solver must give row 0 column 1.
  Eigen::MatrixXd f(2, 2);
  f << 0.1, 5.0,  //
      3.0, inf;
  EXPECT_EQ(hungarian_assignment(f), (std::vector<int>{1, 0}));
  Eigen::MatrixXd none(1, 1);
  none << inf;
  EXPECT_EQ(hungarian_assignment(none), (std::vector<int>{-1}));
  EXPECT_TRUE(hungarian_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(hungarian_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}
