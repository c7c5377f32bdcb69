#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/slam/eval/convex_polyhedron.hpp"
#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/geometry/pose.hpp"

using namespace activemap::slam;
using namespace activemap::slam::eval;

namespace {
ObjectSolid box(const Eigen::Vector3d& c, double yaw, const Eigen::Vector3d& h) {
  return ObjectSolid::cuboid("b", "box", c, yaw, h);
}
}  // namespace

TEST(Iou3d, IdenticalBoxesAreOne) {
  const auto a = box({0.1, 0.2, 0.05}, 0.3, {0.05, 0.03, 0.05});
  EXPECT_NEAR(iou_3d(a, a), 1.0, 1e-12);
}

TEST(Iou3d, DisjointBoxesAreZero) {
  const auto a = box({0, 0, 0}, 0.0, {0.05, 0.05, 0.05});
  const auto b = box({0.2, 0, 0}, 0.4, {0.05, 0.05, 0.05});
  EXPECT_DOUBLE_EQ(iou_3d(a, b), 0.0);
  const auto touching = box({0.1, 0, 0}, 0.0, {0.05, 0.05, 0.05});
  EXPECT_NEAR(iou_3d(a, touching), 0.0, 1e-12);
}

TEST(Iou3d, CubeShiftedByHalfItsSideIsOneThird) {
  const auto a = box({0, 0, 0}, 0.0, {0.5, 0.5, 0.5});
  const auto b = box({0.5, 0, 0}, 0.0, {0.5, 0.5, 0.5});
  EXPECT_NEAR(iou_3d(a, b), 1.0 / 3.0, 1e-12);
  // Shifted along a rotated axis: the same.
  const auto c = box({0, 0, 0}, 0.7, {0.5, 0.5, 0.5});
  const auto d =
      box(Eigen::Vector3d(0.5 * std::cos(0.7), 0.5 * std::sin(0.7), 0), 0.7, {0.5, 0.5, 0.5});
  EXPECT_NEAR(iou_3d(c, d), 1.0 / 3.0, 1e-12);
}

TEST(Iou3d, BoxInsideAnotherIsVolumeRatio) {
  const auto outer = box({0, 0, 0}, 0.2, {0.2, 0.1, 0.1});
  const auto inner = box({0.01, 0.0, 0.0}, 0.5, {0.05, 0.04, 0.03});
  EXPECT_NEAR(iou_3d(outer, inner), inner.volume() / outer.volume(), 1e-12);
  EXPECT_NEAR(iou_3d(inner, outer), inner.volume() / outer.volume(), 1e-12);
}

TEST(Iou3d, YawedUnitCubesMatchTheirFootprintIou) {
  // Two unit cubes, one yawed 45 deg: intersection = octagon x height.
  const auto a = box({0, 0, 0}, 0.0, {0.5, 0.5, 0.5});
  const auto b = box({0, 0, 0}, std::numbers::pi / 4, {0.5, 0.5, 0.5});
  // The intersection is a regular octagon of area 2 (sqrt 2 - 1) (the square minus four
  // corner triangles of area (sqrt 2 / 2 - 1 / 2)^2), so IoU = 2 (sqrt 2 - 1) /
  // (2 - 2 (sqrt 2 - 1)) = 1 / sqrt 2. (1 / (2 sqrt 2 - 1) = 0.547 would be wrong.)
  EXPECT_NEAR(iou_3d(a, b), 1.0 / std::sqrt(2.0), 1e-12);
}

TEST(Iou3d, TiltedCuboidAgainstItselfTurnedAboutSymmetricAxis) {
  // A general rotation; the box is square in its y-z section, so a 90 deg turn about its
  // own x axis maps it onto itself.
  ObjectSolid a;
  a.class_name = "box";
  a.centre = {0.3, -0.1, 0.2};
  a.R_world_object = rotation_from_rpy(0.4, -0.3, 1.1);
  a.half_extents = {0.08, 0.03, 0.03};
  ObjectSolid b = a;
  b.R_world_object = a.R_world_object * rotation_from_rpy(std::numbers::pi / 2, 0, 0);
  EXPECT_NEAR(iou_3d(a, b), 1.0, 1e-9);
  // Turned about a non-symmetric axis it is not.
  ObjectSolid c = a;
  c.R_world_object = a.R_world_object * rotation_from_rpy(0, 0, std::numbers::pi / 2);
  EXPECT_LT(iou_3d(a, c), 0.5);
}

TEST(Iou3d, TiltedPolyhedronVolumeIsExact) {
  const Eigen::Matrix3d R = rotation_from_rpy(0.3, 0.6, -0.9);
  const Eigen::Vector3d h(0.1, 0.2, 0.3);
  EXPECT_NEAR(volume(box_polyhedron(Eigen::Vector3d(1, 2, 3), R, h)), 8 * h.prod(), 1e-12);
  // Clip by a plane through the centre: half the volume.
  const auto half = clip(box_polyhedron(Eigen::Vector3d::Zero(), R, h),
                         HalfSpace{Eigen::Vector3d(1, 1, 1).normalized(), 0.0});
  EXPECT_NEAR(volume(half), 4 * h.prod(), 1e-12);
}

TEST(Iou3d, CylinderPairWithKnownLens) {
  // Unit discs, centres 1 apart: lens = 2 pi / 3 - sqrt(3) / 2; heights overlap by half.
  const auto a = ObjectSolid::cylinder("a", "cup", {0, 0, 1.0}, 1.0, 1.0);
  const auto b = ObjectSolid::cylinder("b", "cup", {1, 0, 2.0}, 1.0, 1.0);
  const double lens = 2.0 * std::numbers::pi / 3.0 - std::sqrt(3.0) / 2.0;
  const double inter = lens * 1.0;
  EXPECT_NEAR(intersection_volume(a, b), inter, 1e-12);
  EXPECT_NEAR(iou_3d(a, b), inter / (2 * 2 * std::numbers::pi - inter), 1e-12);
  EXPECT_NEAR(iou_3d(a, a), 1.0, 1e-12);
}

TEST(Iou3d, CuboidAgainstCylinder) {
  // A cylinder inside a box: ratio of volumes (the 64-gon keeps the cylinder's volume).
  const auto cyl = ObjectSolid::cylinder("c", "cup", {0, 0, 0.05}, 0.04, 0.05);
  const auto big = box({0, 0, 0.05}, 0.3, {0.1, 0.1, 0.1});
  EXPECT_NEAR(iou_3d(cyl, big), cyl.volume() / big.volume(), 1e-9);
  // The square circumscribing the disc, same height: IoU = pi / 4 (approximation error
  // of the polygonised disc below 0.2 %).
  const auto sq = box({0, 0, 0.05}, 0.0, {0.04, 0.04, 0.05});
  EXPECT_NEAR(iou_3d(cyl, sq), std::numbers::pi / 4.0, 2e-3);
  EXPECT_NEAR(iou_3d(sq, cyl), std::numbers::pi / 4.0, 2e-3);
}

TEST(Iou3d, InvalidInputIsNanNotACrash) {
  auto a = box({0, 0, 0}, 0.0, {0.05, 0.05, 0.05});
  auto b = a;
  b.centre.x() = std::nan("");
  EXPECT_TRUE(std::isnan(iou_3d(a, b)));
  b = a;
  b.half_extents.z() = 0.0;
  EXPECT_TRUE(std::isnan(iou_3d(a, b)));
}
