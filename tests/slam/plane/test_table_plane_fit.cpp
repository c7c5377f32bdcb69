#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "activemap/slam/plane/table_plane_fit.hpp"

using namespace activemap::slam;

TEST(TablePlaneFit, RecoversATiltedNoisyTableAmongObjectsAndOutliers) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.0015);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const Eigen::Vector3d n_true = Eigen::Vector3d(0.05, -0.03, 1.0).normalized();
  const double d_true = -0.02;
  // An orthonormal basis of the plane.
  const Eigen::Vector3d e1 = n_true.unitOrthogonal(), e2 = n_true.cross(e1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 3000; ++i) pts.push_back(-d_true * n_true + u(rng) * e1 + u(rng) * e2 + noise(rng) * n_true);
  // A box standing on it (a vertical side is a plane too, but not within 30 deg of up),
  for (int i = 0; i < 1500; ++i) pts.push_back({0.1 + 0.05 * (u(rng) + 0.4), 0.2, 0.02 + 0.2 * (u(rng) + 0.4)});
  // and scattered outliers and NaNs.
  for (int i = 0; i < 300; ++i) pts.push_back({u(rng), u(rng), u(rng)});
  pts.push_back({std::nan(""), 0, 0});
  const TablePlaneFit fit = fit_table_plane(pts);
  ASSERT_TRUE(fit.ok) << fit.why;
  EXPECT_LT(std::acos(std::min(1.0, fit.plane.normal.dot(n_true))) * 180.0 / std::numbers::pi, 0.3);
  EXPECT_NEAR(fit.plane.d, d_true, 0.001);
  EXPECT_GT(fit.inliers.size(), 2700u);
  EXPECT_LT(fit.rms_m, 0.003);
}

TEST(TablePlaneFit, FailsClearlyWithoutAnUprightPlane) {
  std::vector<Eigen::Vector3d> wall;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) wall.push_back({0.5, i * 0.01, j * 0.01});  // a vertical plane only
  const TablePlaneFit fit = fit_table_plane(wall);
  EXPECT_FALSE(fit.ok);
  EXPECT_FALSE(fit.why.empty());
  EXPECT_FALSE(fit_table_plane({}).ok);
}
