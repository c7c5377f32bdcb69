// An object's points on a 4 mm voxel grid with a points budget (slam/mapping/object_voxels.hpp):
// under the budget exactly the first point per voxel, over it exactly those of a seeded share
// of the voxels, the share of stray points unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>

#include "activemap/slam/mapping/object_voxels.hpp"

using namespace activemap::slam;

namespace {
// Points on the five faces (no bottom) of an axis-aligned box, with Gaussian noise.
std::vector<Eigen::Vector3d> box_surface(const Eigen::Vector3d& half, int n, double sigma_m,
                                         uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> face(0, 4);
  std::normal_distribution<double> g(0.0, sigma_m);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d l(u(rng), u(rng), u(rng));
    const int f = face(rng);
    if (f < 4)
      l[f / 2] = (f % 2) ? -1.0 : 1.0;
    else
      l.z() = 1.0;
    pts.push_back(l.cwiseProduct(half) + Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  return pts;
}

std::vector<Eigen::Vector3d> sorted(std::vector<Eigen::Vector3d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() ||
           (a.x() == b.x() && (a.y() < b.y() || (a.y() == b.y() && a.z() < b.z())));
  });
  return p;
}

// The first point per voxel, as the mapper kept them before the budget.
std::vector<Eigen::Vector3d> first_per_voxel(const std::vector<Eigen::Vector3d>& pts, double cell) {
  std::unordered_map<VoxelKey, Eigen::Vector3d, VoxelKeyHash> v;
  for (const auto& p : pts) v.try_emplace(VoxelKey::of(p, 1.0 / cell), p);
  std::vector<Eigen::Vector3d> out;
  for (const auto& [k, p] : v) out.push_back(p);
  return sorted(out);
}
}  // namespace

TEST(ObjectVoxels, UnderTheBudgetItKeepsTheFirstPointPerVoxel) {
  const auto a = box_surface({0.05, 0.04, 0.06}, 3000, 0.001, 1);
  const auto b = box_surface({0.05, 0.04, 0.06}, 3000, 0.001, 2);
  ObjectVoxels capped(0.004, 100000), plain(0.004, 0);
  capped.add(a);
  capped.add(b);
  plain.add(a);
  plain.add(b);
  std::vector<Eigen::Vector3d> all = a;
  all.insert(all.end(), b.begin(), b.end());
  const auto expected = first_per_voxel(all, 0.004);
  EXPECT_EQ(capped.points(), expected);
  EXPECT_EQ(plain.points(), expected);
  EXPECT_EQ(capped.level(), 0);
  EXPECT_TRUE(capped.centroid().isApprox(plain.centroid()));
}

TEST(ObjectVoxels, OverTheBudgetItKeepsASeededShareOfTheUnbudgetedPoints) {
  // A 0.8 x 0.45 x 0.55 m cabinet's surface with 6 mm noise (2 m from a Kinect-like camera),
  // added in four parts (four views).
  const Eigen::Vector3d half(0.40, 0.225, 0.275);
  ObjectVoxels plain(0.004, 0), capped(0.004, 12000, 5);
  for (uint64_t view = 0; view < 4; ++view) {
    const auto pts = box_surface(half, 30000, 0.006, 10 + view);
    plain.add(pts);
    capped.add(pts);
  }
  ASSERT_GT(plain.size(), 2u * 12000u) << "the budget binds";
  EXPECT_LE(capped.size(), 12000u);
  EXPECT_GT(capped.size(), 12000u * 4 / 10) << "one halving too many";
  EXPECT_GE(capped.level(), 1);
  EXPECT_EQ(capped.cell_m(), 0.004) << "the grid stays";
  // Exactly the unbudgeted points of the kept voxels.
  std::vector<Eigen::Vector3d> expected;
  for (const auto& p : plain.points())
    if (capped.kept(VoxelKey::of(p, 1.0 / 0.004))) expected.push_back(p);
  EXPECT_EQ(capped.points(), expected);
  const double share = static_cast<double>(capped.size()) / static_cast<double>(plain.size());
  EXPECT_NEAR(share, std::ldexp(1.0, -capped.level()), 0.1 * std::ldexp(1.0, -capped.level()));
  // Another seed keeps other voxels.
  ObjectVoxels other_seed(0.004, 12000, 6);
  other_seed.add(box_surface(half, 30000, 0.006, 10));
  other_seed.add(box_surface(half, 30000, 0.006, 11));
  other_seed.add(box_surface(half, 30000, 0.006, 12));
  other_seed.add(box_surface(half, 30000, 0.006, 13));
  EXPECT_NE(other_seed.points(), capped.points());
}

// Stray points around a surface (floor noise the background filters left) thin as much as
// the surface does: their share stays, where a coarser voxel grid would keep each of them
// and merge the surface's points, raising the share of outliers several times.
TEST(ObjectVoxels, TheShareOfStrayPointsStays) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-0.3, 0.3), far(-0.6, 0.6);
  std::normal_distribution<double> g(0.0, 0.006);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 80000; ++i) pts.emplace_back(u(rng), u(rng), g(rng));  // a noisy plane
  for (int i = 0; i < 2000; ++i)
    pts.emplace_back(far(rng), far(rng), 0.05 + 0.1 * std::abs(far(rng)));  // strays
  auto stray_share = [](const ObjectVoxels& v) {
    int n = 0;
    for (const auto& p : v.points()) n += p.z() > 0.04;
    return static_cast<double>(n) / static_cast<double>(v.size());
  };
  ObjectVoxels plain(0.004, 0), capped(0.004, 3000);
  plain.add(pts);
  capped.add(pts);
  ASSERT_GE(capped.level(), 3);
  EXPECT_NEAR(stray_share(capped), stray_share(plain), 0.3 * stray_share(plain));
}

TEST(ObjectVoxels, DeterministicAndMergedAtTheSmallerShare) {
  const Eigen::Vector3d half(0.40, 0.225, 0.275);
  const auto pts = box_surface(half, 60000, 0.006, 5);
  ObjectVoxels a(0.004, 5000), b(0.004, 5000);
  a.add(pts);
  b.add(pts);
  EXPECT_EQ(a.points(), b.points());
  ASSERT_GE(a.level(), 1);
  ObjectVoxels fine(0.004, 5000);
  fine.add(box_surface({0.05, 0.05, 0.05}, 500, 0.001, 6));
  ASSERT_EQ(fine.level(), 0);
  ObjectVoxels merged = fine;
  merged.add(a);
  EXPECT_EQ(merged.level(), a.level()) << "the small one thinned to the other's share";
  EXPECT_LE(merged.size(), 5000u);
  for (const auto& p : merged.points()) EXPECT_TRUE(merged.kept(VoxelKey::of(p, 1.0 / 0.004)));
  a.add(fine);
  EXPECT_EQ(a.points(), merged.points()) << "either order of the merge";
}

TEST(ObjectVoxels, EmptyInputAndABadCellSizeDoNotBreakIt) {
  ObjectVoxels v(-1.0, 10);  // a bad cell falls back to 4 mm
  EXPECT_EQ(v.cell_m(), 0.004);
  v.add(std::vector<Eigen::Vector3d>{});
  EXPECT_TRUE(v.empty());
  EXPECT_TRUE(v.points().empty());
  EXPECT_TRUE(v.centroid().isZero());
}

// Issue 18: the sorted points are kept sorted as batches arrive and the budget thins them;
// they equal those of a cloud sorted once, after the same adds.
TEST(ObjectVoxels, PointsStaySortedAcrossAddsAndThinning) {
  const auto pts = box_surface({0.2, 0.15, 0.1}, 30000, 0.004, 11);
  ObjectVoxels read_between(0.004, 3000, 5), read_at_end(0.004, 3000, 5);
  int thinned = 0;
  for (size_t b = 0; b < pts.size(); b += 2500) {
    const std::vector<Eigen::Vector3d> batch(pts.begin() + static_cast<std::ptrdiff_t>(b),
                                             pts.begin() + static_cast<std::ptrdiff_t>(std::min(b + 2500, pts.size())));
    const int level = read_between.level();
    read_between.add(batch);
    read_at_end.add(batch);
    thinned += read_between.level() > level;
    const auto& p = read_between.points();  // sorted now, then updated by the next add
    ASSERT_EQ(p.size(), read_between.size());
    ASSERT_EQ(p, sorted(p));
  }
  EXPECT_GE(thinned, 2);  // the budget thinned the sorted points more than once
  EXPECT_EQ(read_between.points(), read_at_end.points());
  EXPECT_EQ(read_between.points(), sorted(read_between.points()));
}
