#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "activemap/slam/eval/iou_footprint.hpp"

using namespace activemap::slam;
using namespace activemap::slam::eval;

TEST(Iou2d, UnitSquareYawed45) {
  const auto a = ObjectSolid::cuboid("a", "box", {0, 0, 0.5}, 0.0, {0.5, 0.5, 0.5});
  const auto b =
      ObjectSolid::cuboid("b", "box", {0, 0, 0.1}, std::numbers::pi / 4, {0.5, 0.5, 0.1});
  // The intersection is a regular octagon of area 2 (sqrt 2 - 1) (the square minus four
  // corner triangles of area (sqrt 2 / 2 - 1 / 2)^2), so IoU = 2 (sqrt 2 - 1) /
  // (2 - 2 (sqrt 2 - 1)) = 1 / sqrt 2. (1 / (2 sqrt 2 - 1) = 0.547 would be wrong.)
  EXPECT_NEAR(iou_2d(a, b), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(Iou2d, ShiftedRectangles) {
  const auto a = ObjectSolid::cuboid("a", "box", {0, 0, 0}, 0.0, {1, 0.5, 0.1});
  const auto b = ObjectSolid::cuboid("b", "box", {1, 0, 0}, 0.0, {1, 0.5, 0.1});
  EXPECT_NEAR(iou_2d(a, b), 1.0 / 3.0, 1e-12);
  const auto far = ObjectSolid::cuboid("c", "box", {5, 0, 0}, 0.3, {1, 0.5, 0.1});
  EXPECT_DOUBLE_EQ(iou_2d(a, far), 0.0);
}

TEST(Iou2d, DiscsByLens) {
  const auto a = ObjectSolid::cylinder("a", "cup", {0, 0, 0}, 1.0, 0.1);
  const auto b = ObjectSolid::cylinder("b", "cup", {1, 0, 0}, 1.0, 0.5);
  const double lens = 2.0 * std::numbers::pi / 3.0 - std::sqrt(3.0) / 2.0;
  EXPECT_NEAR(disc_intersection_area({0, 0}, 1.0, {1, 0}, 1.0), lens, 1e-12);
  EXPECT_NEAR(iou_2d(a, b), lens / (2 * std::numbers::pi - lens), 1e-12);
  // Contained disc.
  EXPECT_NEAR(disc_intersection_area({0, 0}, 1.0, {0.2, 0}, 0.5), std::numbers::pi * 0.25, 1e-12);
}

TEST(Iou2d, RectangleAgainstDisc) {
  const auto disc = ObjectSolid::cylinder("c", "cup", {0, 0, 0}, 0.04, 0.05);
  const auto sq = ObjectSolid::cuboid("s", "box", {0, 0, 0}, 0.2, {0.04, 0.04, 0.05});
  EXPECT_NEAR(iou_2d(disc, sq), std::numbers::pi / 4.0, 2e-3);
  EXPECT_NEAR(polygon_area(area_preserving_disc_polygon({0, 0}, 0.04)), std::numbers::pi * 0.0016,
              1e-15);
}

TEST(Iou2d, TiltedBoxFootprintIsHullOfCorners) {
  ObjectSolid t = ObjectSolid::cuboid("t", "box", {0, 0, 0}, 0.0, {0.5, 0.5, 0.5});
  t.R_world_object =
      Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Pitched 45 deg: footprint along x grows to sqrt(2).
  EXPECT_NEAR(polygon_area(cuboid_footprint(t)), std::sqrt(2.0), 1e-12);
}
