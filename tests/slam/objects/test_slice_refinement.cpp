#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/objects/slice_refinement.hpp"

using namespace activemap::slam::objects;

TEST(SliceRefinement, RuleOnCounts) {
  // Lower end: 1 < 10/3 dropped, then 10 vs 30: 10 >= 10 kept.
  EXPECT_EQ(kept_slice_range({1, 10, 30, 30, 30, 30, 30, 30}, 1.0 / 3.0), std::make_pair(1, 7));
  // Walking inward: 0 < 1/3, 1 < 11/3 dropped, 11 >= 30/3 kept; the upper end 2 < 30/3 dropped.
  EXPECT_EQ(kept_slice_range({0, 1, 11, 30, 30, 30, 30, 2}, 1.0 / 3.0), std::make_pair(2, 6));
  EXPECT_EQ(kept_slice_range({0, 1, 9, 30, 30, 30, 30, 2}, 1.0 / 3.0), std::make_pair(3, 6));
  // Never past the middle.
  EXPECT_EQ(kept_slice_range({0, 0, 0, 1}, 1.0 / 3.0).first, 0);  // 0 < 0 is false
  EXPECT_EQ(kept_slice_range({1, 4, 16, 64}, 1.0 / 3.0), std::make_pair(2, 3));
  EXPECT_EQ(kept_slice_range({1, 10, 30, 30}, 1.0 / 3.0, true), std::make_pair(0, 3));
  EXPECT_EQ(kept_slice_range({}, 1.0 / 3.0), std::make_pair(0, -1));
}

TEST(SliceRefinement, SparseFringeIsCutAway) {
  // Dense surface points of a box with half extents (5, 4, 3) cm centred at the origin,
  // plus a sparse fringe (20 points) in one 5 mm slice beyond +x and one beyond -y; the
  // current box includes the fringe: half extents (5.5, 4.5, 3) cm, centre (0.5, -0.5, 0) cm.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d h(0.0499, 0.0399, 0.0299);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 6000; ++i) {
    Eigen::Vector3d p(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
    const int face = i % 5;  // no bottom
    if (face == 0) p.x() = h.x();
    if (face == 1) p.x() = -h.x();
    if (face == 2) p.y() = h.y();
    if (face == 3) p.y() = -h.y();
    if (face == 4) p.z() = h.z();
    pts.push_back(p);
  }
  for (int i = 0; i < 20; ++i) {
    pts.emplace_back(0.0505 + 0.004 * std::abs(u(rng)), u(rng) * h.y(), u(rng) * h.z());
    pts.emplace_back(u(rng) * h.x(), -0.0405 - 0.004 * std::abs(u(rng)), u(rng) * h.z());
  }
  // Express in the frame of the current (fringed) box: centre (0.005, -0.005, 0) -> origin.
  const Eigen::Vector3d box_centre(0.0025, -0.0025, 0.0);
  const Eigen::Vector3d box_half(0.0525, 0.0425, 0.03);
  std::vector<Eigen::Vector3d> local;
  for (const auto& p : pts) local.push_back(p - box_centre);
  const auto r = refine_by_slice_sparsity(local, box_half);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.dropped_high[0], 1);
  EXPECT_EQ(r.dropped_low[1], 1);
  EXPECT_EQ(r.dropped_low[0], 0);
  EXPECT_EQ(r.dropped_high[1], 0);
  const Eigen::Vector3d refined_centre = box_centre + r.centre;
  EXPECT_NEAR(refined_centre.x(), 0.0, 1e-9);
  EXPECT_NEAR(refined_centre.y(), 0.0, 1e-9);
  EXPECT_NEAR(r.half_extents.x(), 0.05, 1e-9);
  EXPECT_NEAR(r.half_extents.y(), 0.04, 1e-9);
  EXPECT_NEAR(r.half_extents.z(), 0.03, 1e-9);
  int kept = 0;
  for (char k : r.keep) kept += k;
  EXPECT_EQ(kept, 6000);
}

TEST(SliceRefinement, BadInput) {
  EXPECT_EQ(refine_by_slice_sparsity({}, {0.05, 0.05, 0.05}).status, Status::too_few_points);
  EXPECT_EQ(refine_by_slice_sparsity({{0, 0, 0}}, {0.05, 0.0, 0.05}).status, Status::degenerate);
  EXPECT_EQ(refine_by_slice_sparsity({{0, 0, 0}}, {std::nan(""), 0.05, 0.05}).status,
            Status::non_finite_input);
  EXPECT_EQ(refine_by_slice_sparsity({{0, 0, 0}}, {100.0, 0.05, 0.05}).status, Status::degenerate);
}
