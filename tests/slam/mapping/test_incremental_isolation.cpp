// An object's isolation forest fitted once and reused (slam/mapping/incremental_isolation.hpp):
// the first call is SPEC 2.4's forest; later calls score only new points, reject a new outlier,
// keep new points of the object, and fit again when the object grew or showed a new side.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "activemap/slam/mapping/incremental_isolation.hpp"

using namespace activemap::slam;

namespace {
// A 1 cm blob around c.
std::vector<Eigen::Vector3d> blob(const Eigen::Vector3d& c, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(c + Eigen::Vector3d(g(rng), g(rng), g(rng)));
  return pts;
}

bool contains(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& p) {
  return std::find(pts.begin(), pts.end(), p) != pts.end();
}

IncrementalIsolationOptions options() {
  IncrementalIsolationOptions o;
  o.forest.seed = objects::isolation_seed(3, 1);
  return o;
}
}  // namespace

TEST(IncrementalIsolation, FirstCallIsTheForestThenOnlyNewPointsAreScored) {
  const Eigen::Vector3d c(0.4, 0.1, 0.05);
  std::vector<Eigen::Vector3d> pts = blob(c, 1000, 1);
  const Eigen::Vector3d stray(0.25, 0.3, 0.2);  // 25 cm off on every axis
  pts.push_back(stray);
  IncrementalIsolation f;
  const auto first = f.inliers(pts, options());
  EXPECT_EQ(first, objects::remove_isolation_outliers(pts, options().forest));
  EXPECT_EQ(f.fits(), 1);
  EXPECT_FALSE(contains(first, stray));

  // A second view: 100 more blob points and a new stray point. No new forest; only the 101
  // new points are scored; the new stray point is rejected, the blob's new points kept.
  const auto more = blob(c, 100, 2);
  const Eigen::Vector3d stray2(0.55, -0.1, -0.12);
  pts.insert(pts.end(), more.begin(), more.end());
  pts.push_back(stray2);
  const auto second = f.inliers(pts, options());
  EXPECT_EQ(f.fits(), 1);
  EXPECT_FALSE(f.fitted_last());
  EXPECT_EQ(f.scored_last(), 101u);
  EXPECT_FALSE(contains(second, stray2));
  EXPECT_FALSE(contains(second, stray));
  int kept = 0;
  for (const auto& p : more) kept += contains(second, p);
  EXPECT_GE(kept, 95);
  // The same points again: nothing to score, the same answer.
  EXPECT_EQ(f.inliers(pts, options()), second);
  EXPECT_EQ(f.scored_last(), 0u);
}

TEST(IncrementalIsolation, ANewSideOrGrowthFitsAgain) {
  const Eigen::Vector3d c(0.4, 0.1, 0.05);
  std::vector<Eigen::Vector3d> pts = blob(c, 600, 3);
  IncrementalIsolation f;
  f.inliers(pts, options());
  ASSERT_EQ(f.fits(), 1);
  // A side not seen before, 6 cm away (outside the fitted points' box): an old forest would
  // isolate its points quickly; a new one is fitted and keeps them.
  const auto side = blob(c + Eigen::Vector3d(0.06, 0.0, 0.0), 200, 4);
  const auto old_scores = objects::IsolationForestModel::fit(pts, options().forest).scores(side);
  const auto old_kept = std::count_if(old_scores.begin(), old_scores.end(), [](double s) { return s <= 0.6; });
  pts.insert(pts.end(), side.begin(), side.end());
  const auto with_side = f.inliers(pts, options());
  EXPECT_EQ(f.fits(), 2);
  EXPECT_TRUE(f.fitted_last());
  int kept = 0;
  for (const auto& p : side) kept += contains(with_side, p);
  EXPECT_GE(kept, 180);
  EXPECT_LT(old_kept, kept - 20) << "the forest of the first view alone would have rejected the new side";
  EXPECT_EQ(with_side, objects::remove_isolation_outliers(pts, options().forest));
  // Growth inside its box: up to twice the points of the last fit the forest stays, beyond
  // it a new one is fitted.
  const auto inside = blob(c, 700, 5);
  pts.insert(pts.end(), inside.begin(), inside.begin() + 700);
  f.inliers(pts, options());
  EXPECT_EQ(f.fits(), 2);
  EXPECT_EQ(f.scored_last(), 700u);
  const auto more = blob(c, 200, 6);
  pts.insert(pts.end(), more.begin(), more.end());
  f.inliers(pts, options());
  EXPECT_EQ(f.fits(), 3);
  // Too few points: the forest's skip rule, every point kept.
  const std::vector<Eigen::Vector3d> few(pts.begin(), pts.begin() + 20);
  EXPECT_EQ(f.inliers(few, options()), few);
  // Reset: the next call fits afresh.
  f.reset();
  f.inliers(pts, options());
  EXPECT_EQ(f.fits(), 4);
}
