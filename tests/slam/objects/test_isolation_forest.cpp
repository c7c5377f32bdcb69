#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/objects/isolation_forest.hpp"

using namespace activemap::slam::objects;

TEST(IsolationForest, AveragePathLengthC) {
  EXPECT_EQ(isolation_c(0), 0.0);
  EXPECT_EQ(isolation_c(1), 0.0);
  EXPECT_EQ(isolation_c(2), 1.0);
  // c(n) = 2 (ln(n-1) + 0.5772156649) - 2 (n-1)/n
  EXPECT_NEAR(isolation_c(3), 2 * (std::log(2.0) + 0.5772156649) - 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(isolation_c(256), 10.244770, 1e-5);
  EXPECT_NEAR(isolation_c(128), 2 * (std::log(127.0) + 0.5772156649) - 2 * 127.0 / 128.0, 1e-12);
}

namespace {
std::vector<Eigen::Vector3d> blob_with_outliers(int n_in, std::uint64_t seed,
                                                std::vector<Eigen::Vector3d>* outliers) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 0.01);  // 1 cm blob
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n_in; ++i) pts.emplace_back(0.4 + n(rng), 0.1 + n(rng), 0.05 + n(rng));
  // Far in general directions (15-35 cm from the blob on two or three axes). Points far
  // on one axis only score lower (~0.6): axis-parallel splits and the outliers' own
  // spread mask them (see docs/objects.md).
  *outliers = {{0.2, 0.3, 0.2},  {0.55, -0.05, -0.1}, {0.7, 0.4, 0.05},   {0.4, 0.35, 0.25},
               {0.5, 0.2, 0.15}, {0.3, 0.0, -0.05},   {0.6, -0.15, 0.25}, {0.15, -0.1, -0.1}};
  pts.insert(pts.end(), outliers->begin(), outliers->end());
  return pts;
}
}  // namespace

TEST(IsolationForest, RemovesFarOutliersKeepsTheBlob) {
  std::vector<Eigen::Vector3d> outliers;
  const int n_in = 1000;
  const auto pts = blob_with_outliers(n_in, 4, &outliers);
  const auto r = isolation_forest(pts, {.seed = isolation_seed(7, 3)});
  ASSERT_EQ(r.status, Status::ok);
  int kept_inliers = 0;
  for (int i = 0; i < n_in; ++i) kept_inliers += r.keep[i];
  EXPECT_GE(kept_inliers, 0.95 * n_in);
  for (size_t k = 0; k < outliers.size(); ++k) {
    EXPECT_FALSE(r.keep[n_in + k]) << "outlier " << k << " score " << r.scores[n_in + k];
    EXPECT_GT(r.scores[n_in + k], 0.6);
  }
  // Deterministic per seed.
  const auto again = isolation_forest(pts, {.seed = isolation_seed(7, 3)});
  EXPECT_EQ(again.scores, r.scores);
  EXPECT_EQ(remove_isolation_outliers(pts, {.seed = isolation_seed(7, 3)}).size(),
            pts.size() - static_cast<size_t>(r.removed));
}

TEST(IsolationForest, SmallInputSkippedAndNanPointsDropped) {
  std::vector<Eigen::Vector3d> few(29, Eigen::Vector3d(0.1, 0.2, 0.3));
  few[5] = Eigen::Vector3d(5, 5, 5);
  const auto r = isolation_forest(few);
  EXPECT_EQ(r.status, Status::skipped);
  EXPECT_EQ(r.removed, 0);
  for (char k : r.keep) EXPECT_TRUE(k);
  std::vector<Eigen::Vector3d> outliers;
  auto pts = blob_with_outliers(200, 5, &outliers);
  pts[10].y() = std::nan("");
  const auto s = isolation_forest(pts);
  EXPECT_EQ(s.status, Status::ok);
  EXPECT_FALSE(s.keep[10]);
  EXPECT_TRUE(std::isnan(s.scores[10]));
  EXPECT_EQ(isolation_forest({}).status, Status::skipped);
  // All points identical: every tree is a single leaf; nothing crashes.
  const auto same = isolation_forest(std::vector<Eigen::Vector3d>(100, Eigen::Vector3d::Ones()));
  EXPECT_EQ(same.status, Status::ok);
}

// Issue 18: the fitted model scores as isolation_forest does, and scores points it was not
// fitted on: a new far point high, a new point inside the blob low.
TEST(IsolationForest, FittedModelScoresLikeTheForestAndScoresNewPoints) {
  std::vector<Eigen::Vector3d> outliers;
  const auto pts = blob_with_outliers(1000, 4, &outliers);
  const IsolationForestOptions o{.seed = isolation_seed(7, 3)};
  const IsolationForestModel model = IsolationForestModel::fit(pts, o);
  ASSERT_FALSE(model.empty());
  EXPECT_EQ(model.subsample(), 256);
  EXPECT_EQ(model.scores(pts), isolation_forest(pts, o).scores);
  const auto fresh = model.scores({{0.4, 0.1, 0.05}, {0.1, 0.45, 0.3}, {std::nan(""), 0.0, 0.0}});
  EXPECT_LT(fresh[0], 0.5);
  EXPECT_GT(fresh[1], 0.6);
  EXPECT_TRUE(std::isnan(fresh[2]));
  EXPECT_TRUE(IsolationForestModel::fit(std::vector<Eigen::Vector3d>(29, Eigen::Vector3d::Ones()), o).empty());
  EXPECT_TRUE(IsolationForestModel().empty());
}
