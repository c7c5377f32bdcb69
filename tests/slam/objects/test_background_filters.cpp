#include <gtest/gtest.h>

#include "activemap/slam/objects/background_filters.hpp"

using namespace activemap::slam::objects;

TEST(BoxPlotDepth, FenceAndKeep) {
  // 1..9: Q1 = 3, Q3 = 7, IQR = 4 -> fence 13.
  EXPECT_DOUBLE_EQ(boxplot_upper_fence({9, 1, 2, 3, 4, 5, 6, 7, 8}), 13.0);
  const std::vector<double> d = {0.50, 0.51, 0.52, 0.50, 0.53, 0.51, 1.20, std::nan(""), 0.52};
  const auto keep = depth_boxplot_keep(d);
  EXPECT_EQ(keep, (std::vector<char>{1, 1, 1, 1, 1, 1, 0, 0, 1}));
  EXPECT_TRUE(std::isnan(boxplot_upper_fence({})));
  EXPECT_TRUE(depth_boxplot_keep({}).empty());
  EXPECT_EQ(select_kept(d, keep).size(), 7u);
}

TEST(TableDistance, DropsWithinOneCentimetreAndBelow) {
  const Eigen::Hyperplane<double, 3> table(Eigen::Vector3d(0, 0, 2.0), 0.0);  // z = 0, not unit
  const std::vector<Eigen::Vector3d> p = {
      {0, 0, 0.005}, {0, 0, 0.02}, {0, 0, -0.05}, {0, 0, 0.0101}, {std::nan(""), 0, 0.5}};
  EXPECT_EQ(table_distance_keep(p, table), (std::vector<char>{0, 1, 0, 1, 0}));
  const Eigen::Hyperplane<double, 3> raised(Eigen::Vector3d::UnitZ(), -0.1);  // z = 0.1
  EXPECT_EQ(table_distance_keep({{0, 0, 0.105}, {0, 0, 0.2}}, raised), (std::vector<char>{0, 1}));
  EXPECT_EQ(
      table_distance_keep({{0, 0, 1}}, Eigen::Hyperplane<double, 3>(Eigen::Vector3d::Zero(), 0.0)),
      (std::vector<char>{0}));
}
