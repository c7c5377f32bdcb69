// A block dropped into a hollow cup (physics::GraspObject::hollow) stays inside it: its
// centre ends within the cup's inner radius, below the rim, resting on the bottom disc.
// The same drop onto a solid cylinder of the cup's size leaves the block on top: the test
// would fail if the cup were not hollow.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/physics/grasp_world.hpp"

namespace activemap::physics {
namespace {

constexpr double kCupD = 0.10, kCupH = 0.10, kBlock = 0.035;

GraspObject cup(bool hollow) {
  GraspObject c;
  c.name = "cup";
  c.shape = slam::ObjectShape::cylinder;
  c.T_world_object = Eigen::Translation3d(0.40, 0.10, 0.5 * kCupH) * Eigen::Isometry3d::Identity();
  c.size = Eigen::Vector3d(kCupD, kCupD, kCupH);
  c.mass_kg = 0.25;
  c.hollow = hollow;
  return c;
}

GraspObject block_above(double dx, double dy) {
  GraspObject b;
  b.name = "block";
  b.T_world_object = Eigen::Translation3d(0.40 + dx, 0.10 + dy, kCupH + 0.02 + 0.5 * kBlock) *
                     Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  b.size = Eigen::Vector3d::Constant(kBlock);
  b.mass_kg = 0.05;
  return b;
}

// The block's centre in the cup's frame after the drop and 1.5 s of settling.
Eigen::Vector3d drop(bool hollow, double dx, double dy) {
  GraspWorldOptions opt;
  opt.settle_s = 0.0;
  const Eigen::Isometry3d far_away(Eigen::Translation3d(0.0, -0.8, 0.8));
  GraspWorld w(0.0, {cup(hollow), block_above(dx, dy)}, GripperBodies{}, far_away, opt);
  w.wait(1.5);
  return w.object_pose(0).inverse() * w.object_pose(1).translation();
}

TEST(HollowCup, BlockDroppedAtTheCentreStaysInside) {
  const Eigen::Vector3d p = drop(true, 0.0, 0.0);
  EXPECT_LT(std::hypot(p.x(), p.y()), 0.5 * kCupD - 0.006 - 0.5 * kBlock);
  // On the 8 mm bottom disc: centre = -h/2 + 8 mm + half the block, within 2 mm.
  EXPECT_NEAR(p.z(), -0.5 * kCupH + 0.008 + 0.5 * kBlock, 0.002);
}

TEST(HollowCup, BlockDroppedOffCentreStaysInside) {
  const Eigen::Vector3d p = drop(true, 0.015, -0.01);
  EXPECT_LT(std::hypot(p.x(), p.y()), 0.5 * kCupD - 0.006);
  EXPECT_LT(p.z(), 0.5 * kCupH - 0.5 * kBlock);
}

TEST(HollowCup, SolidCylinderKeepsTheBlockOnTop) {
  const Eigen::Vector3d p = drop(false, 0.0, 0.0);
  EXPECT_NEAR(p.z(), 0.5 * kCupH + 0.5 * kBlock, 0.003);
}

TEST(HollowCup, StandsUprightOnTheDesk) {
  // Alone on the desk it rests upright with its bottom on the desk.
  GraspWorld w(0.0, {cup(true)}, GripperBodies{}, Eigen::Isometry3d(Eigen::Translation3d(0.0, -0.8, 0.8)));
  w.wait(0.5);
  EXPECT_NEAR(w.lowest_z(0), 0.0, 0.002);
  EXPECT_GT(w.object_pose(0).linear()(2, 2), std::cos(2.0 * 3.14159265358979 / 180.0));
}

}  // namespace
}  // namespace activemap::physics
