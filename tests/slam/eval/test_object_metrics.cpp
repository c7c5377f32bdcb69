#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/eval/object_metrics.hpp"

using namespace activemap::slam;
using namespace activemap::slam::eval;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

TEST(YawError, WrapAroundAtPlusMinus180) {
  EXPECT_NEAR(yaw_error_deg(179 * kDeg, -179 * kDeg, YawSymmetry::half), 2.0, 1e-9);
  EXPECT_NEAR(yaw_error_deg(-179 * kDeg, 179 * kDeg, YawSymmetry::half), 2.0, 1e-9);
  // A rectangle turned by 180 deg is the same rectangle.
  EXPECT_NEAR(yaw_error_deg(10 * kDeg, -170 * kDeg, YawSymmetry::half), 0.0, 1e-9);
  EXPECT_NEAR(yaw_error_deg(10 * kDeg, 100 * kDeg, YawSymmetry::half), 90.0, 1e-9);
}

TEST(YawError, SquareFootprintHas90DegSymmetry) {
  EXPECT_NEAR(yaw_error_deg(10 * kDeg, 100 * kDeg, YawSymmetry::quarter), 0.0, 1e-9);
  EXPECT_NEAR(yaw_error_deg(44 * kDeg, -44 * kDeg, YawSymmetry::quarter), 2.0, 1e-9);
  EXPECT_NEAR(yaw_error_deg(1 * kDeg, 359 * kDeg, YawSymmetry::quarter), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(yaw_error_deg(1.0, 2.0, YawSymmetry::none), 0.0);
  EXPECT_TRUE(std::isnan(yaw_error_deg(std::nan(""), 0.0, YawSymmetry::half)));
  const auto square = ObjectSolid::cuboid("s", "box", {0, 0, 0}, 0.0, {0.05, 0.051, 0.1});
  const auto rect = ObjectSolid::cuboid("r", "box", {0, 0, 0}, 0.0, {0.05, 0.08, 0.1});
  const auto cyl = ObjectSolid::cylinder("c", "cup", {0, 0, 0}, 0.04, 0.05);
  EXPECT_EQ(yaw_symmetry(square), YawSymmetry::quarter);
  EXPECT_EQ(yaw_symmetry(rect), YawSymmetry::half);
  EXPECT_EQ(yaw_symmetry(cyl), YawSymmetry::none);
}

TEST(ObjectMetrics, SwappedExtentsAreTheSameBoxNot90DegOff) {
  // 16 x 7 cm at 60 deg is the solid 7 x 16 cm at 150 deg (or -30 deg).
  const auto truth = ObjectSolid::cuboid("t", "box", {0.4, 0.0, 0.1}, 60 * kDeg, {0.08, 0.035, 0.1});
  const auto swapped = ObjectSolid::cuboid("e", "box", {0.4, 0.0, 0.1}, -28 * kDeg, {0.035, 0.08, 0.1});
  EXPECT_NEAR(long_axis_yaw(swapped), 62 * kDeg, 1e-12);
  const auto m = evaluate_objects({swapped}, {truth});
  ASSERT_EQ(m.rows.size(), 1u);
  ASSERT_TRUE(m.rows[0].yae_deg.has_value());
  EXPECT_NEAR(*m.rows[0].yae_deg, 2.0, 1e-9);
}

TEST(ObjectMetrics, MatchingByClassAndDistanceWithMissed) {
  std::vector<ObjectSolid> truth = {
      ObjectSolid::cuboid("box_a", "box", {0.0, 0.0, 0.05}, 0.0, {0.05, 0.03, 0.05}),
      ObjectSolid::cuboid("box_b", "box", {0.3, 0.0, 0.05}, 0.0, {0.05, 0.03, 0.05}),
      ObjectSolid::cylinder("cup", "cup", {0.1, 0.2, 0.05}, 0.04, 0.05),
      ObjectSolid::cuboid("book", "book", {0.5, 0.5, 0.02}, 0.0, {0.1, 0.15, 0.02}),
  };
  std::vector<ObjectSolid> est = {
      // listed in the other order: the Hungarian pairs by distance
      ObjectSolid::cuboid("e0", "box", {0.31, 0.0, 0.05}, 3 * kDeg, {0.05, 0.03, 0.05}),
      ObjectSolid::cuboid("e1", "box", {0.0, 0.02, 0.05}, 0.0, {0.05, 0.03, 0.05}),
      ObjectSolid::cylinder("e2", "cup", {0.1, 0.2, 0.05}, 0.04, 0.05),
      ObjectSolid::cuboid("e3", "bowl", {0.5, 0.5, 0.02}, 0.0, {0.1, 0.15, 0.02}),  // wrong class
  };
  const auto m = evaluate_objects(est, truth);
  ASSERT_EQ(m.rows.size(), 4u);
  EXPECT_EQ(m.rows[0].estimated_name, "e1");
  EXPECT_EQ(m.rows[1].estimated_name, "e0");
  EXPECT_NEAR(*m.rows[0].cde_cm, 2.0, 1e-9);
  EXPECT_NEAR(*m.rows[1].cde_cm, 1.0, 1e-9);
  EXPECT_NEAR(*m.rows[1].yae_deg, 3.0, 1e-9);
  EXPECT_NEAR(m.rows[2].iou3d, 1.0, 1e-12);
  EXPECT_FALSE(m.rows[2].yae_deg.has_value());
  EXPECT_FALSE(m.rows[3].matched);
  EXPECT_DOUBLE_EQ(m.rows[3].iou3d, 0.0);
  EXPECT_EQ(m.missed, 1);
  EXPECT_EQ(m.matched, 3);
  EXPECT_EQ(m.false_positives, 1);
  const double mean3d = (m.rows[0].iou3d + m.rows[1].iou3d + 1.0 + 0.0) / 4.0;
  EXPECT_NEAR(m.mean_iou3d, mean3d, 1e-12);
  EXPECT_NEAR(m.mean_cde_cm, 1.0, 1e-9);
  EXPECT_NEAR(m.mean_yae_deg, 1.5, 1e-9);
}

TEST(ObjectMetrics, EmptyAndInvalidInputs) {
  const auto none = evaluate_objects({}, {});
  EXPECT_EQ(none.rows.size(), 0u);
  EXPECT_EQ(none.mean_iou3d, 0.0);
  std::vector<ObjectSolid> truth = {
      ObjectSolid::cuboid("a", "box", {0, 0, 0}, 0.0, {0.05, 0.05, 0.05})};
  auto bad = truth;
  bad[0].centre.x() = std::nan("");
  const auto m = evaluate_objects(bad, truth);
  EXPECT_EQ(m.missed, 1);
  EXPECT_EQ(m.invalid, 1);
  EXPECT_EQ(m.false_positives, 0);
  // A distance gate.
  auto far = truth;
  far[0].centre.x() = 1.0;
  EXPECT_EQ(evaluate_objects(far, truth, {.max_match_distance = 0.1}).missed, 1);
  EXPECT_EQ(evaluate_objects(far, truth).matched, 1);
}
