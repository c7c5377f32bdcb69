// The grasp world on an isolated box with hand-set gripper poses: centred, the pinch lifts
// it 10 cm and holds it; 5 cm off (either horizontal axis) it fails; a force limit below
// what friction needs lets a heavy object slip (0.5 kg at friction 0.6 x 1.0 needs
// m g / (2 mu) = 4.1 N per finger); bad input throws.
#include <gtest/gtest.h>

#include "activemap/physics/grasp_world.hpp"

namespace activemap::physics {
namespace {

// The MICO's pads as gripper_geometry() measures them (tests/hw/grasp): 12.2 cm open.
GripperBodies mico_like() {
  GripperBodies g;
  g.max_opening_m = 0.122;
  g.pad_thickness_m = 0.015;
  g.pad_width_m = 0.0226;
  g.pad_length_m = 0.039;
  g.pad_centre_y_m = -0.0025;
  g.pad_front_z_m = 0.0024;
  g.palm_min = Eigen::Vector3d(-0.0543, -0.0315, -0.16);
  g.palm_max = Eigen::Vector3d(0.0543, 0.0315, -0.0396);
  return g;
}

// The gripper pointing down, closing along world x, fingertips at `tip` (world).
Eigen::Isometry3d down_at(const Eigen::Vector3d& tip, const GripperBodies& g) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  T.translation() = tip - T.linear() * Eigen::Vector3d(0, g.pad_centre_y_m, g.pad_front_z_m);
  return T;
}

GraspObject box(double mass = 0.08) {
  GraspObject o;
  o.name = "block";
  o.shape = slam::ObjectShape::cuboid;
  o.T_world_object.translation() = Eigen::Vector3d(0.40, 0.0, 0.025);
  o.size = Eigen::Vector3d(0.05, 0.05, 0.05);
  o.mass_kg = mass;
  return o;
}

GraspTrialPoses poses_at(const Eigen::Vector3d& tip, const GripperBodies& g) {
  GraspTrialPoses p;
  p.T_world_ee_grasp = down_at(tip, g);
  p.T_world_ee_pregrasp = down_at(tip + Eigen::Vector3d(0, 0, 0.10), g);
  p.T_world_ee_lift = p.T_world_ee_pregrasp;
  return p;
}

TEST(GraspWorld, ObjectsRestWhereTheyArePut) {
  const GripperBodies g = mico_like();
  GraspWorld world(0.0, {box()}, g, down_at({0.2, 0.3, 0.3}, g));
  world.wait(1.0);
  EXPECT_LT((world.object_pose(0).translation() - Eigen::Vector3d(0.40, 0.0, 0.025)).norm(), 0.002);
  EXPECT_NEAR(world.lowest_z(0), 0.0, 0.002);
  EXPECT_NEAR(world.finger_gap_m(), 0.122, 0.002);  // open
}

TEST(GraspWorld, CentredPinchLiftsAndHoldsTheBox) {
  const GripperBodies g = mico_like();
  GraspWorld world(0.0, {box()}, g, down_at({0.2, 0.3, 0.3}, g));
  const GraspTrialResult r = run_grasp_trial(world, 0, poses_at({0.40, 0.0, 0.015}, g));
  EXPECT_TRUE(r.success) << r.why;
  EXPECT_TRUE(r.between_fingers);
  EXPECT_GT(r.lift_m, 0.09);          // lifted 10 cm, little slip
  EXPECT_NEAR(r.finger_gap_m, 0.05, 0.004);  // closed on the 5 cm box
}

TEST(GraspWorld, PinchFiveCentimetresOffFails) {
  const GripperBodies g = mico_like();
  for (const Eigen::Vector3d& off : {Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0.05, 0, 0)}) {
    GraspWorld world(0.0, {box()}, g, down_at({0.2, 0.3, 0.3}, g));
    const GraspTrialResult r = run_grasp_trial(world, 0, poses_at(Eigen::Vector3d(0.40, 0.0, 0.015) + off, g));
    EXPECT_FALSE(r.success) << "offset " << off.transpose();
    EXPECT_FALSE(r.why.empty());
    EXPECT_LT(r.lift_m, 0.08);
  }
}

TEST(GraspWorld, WeakFingersLetAHeavyObjectSlip) {
  GripperBodies g = mico_like();
  GraspObject bottle;
  bottle.name = "bottle";
  bottle.shape = slam::ObjectShape::cylinder;
  bottle.size = Eigen::Vector3d(0.07, 0.07, 0.22);
  bottle.T_world_object.translation() = Eigen::Vector3d(0.45, 0.0, 0.11);
  bottle.mass_kg = 0.5;
  const GraspTrialPoses p = poses_at({0.45, 0.0, 0.195}, g);
  {
    GraspWorld strong(0.0, {bottle}, g, down_at({0.2, 0.3, 0.4}, g));
    const GraspTrialResult r = run_grasp_trial(strong, 0, p);
    EXPECT_TRUE(r.success) << r.why;
  }
  g.finger_force_n = 1.0;  // below the 4.1 N friction needs
  GraspWorld weak(0.0, {bottle}, g, down_at({0.2, 0.3, 0.4}, g));
  const GraspTrialResult r = run_grasp_trial(weak, 0, p);
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.lift_m, 0.08);
}

TEST(GraspWorld, PreshapedOpeningAndPadsAlongTheApproach) {
  const GripperBodies g = mico_like();
  GraspWorld world(0.0, {box()}, g, down_at({0.2, 0.3, 0.3}, g));
  world.set_open_gap(0.07);
  world.teleport_ee(down_at({0.2, 0.3, 0.3}, g));
  world.wait(0.5);
  EXPECT_NEAR(world.finger_gap_m(), 0.07, 0.001);  // the open motor stops at the pre-shape
  // Pads 3 cm further along the approach (down): a pinch whose hand is 3 cm higher still
  // takes the box.
  world.set_pad_front(g.pad_front_z_m + 0.03);
  GraspTrialPoses p = poses_at({0.40, 0.0, 0.045}, g);
  p.open_gap_m = 0.07;
  p.pad_front_z_m = g.pad_front_z_m + 0.03;
  const GraspTrialResult r = run_grasp_trial(world, 0, p);
  EXPECT_TRUE(r.success) << r.why;
  EXPECT_NEAR(r.finger_gap_m, 0.05, 0.004);
}

TEST(GraspWorld, BadInputThrows) {
  const GripperBodies g = mico_like();
  GraspObject bad = box();
  bad.mass_kg = 0.0;
  EXPECT_THROW(GraspWorld(0.0, {bad}, g, Eigen::Isometry3d::Identity()), std::invalid_argument);
  bad = box();
  bad.size.x() = -0.01;
  EXPECT_THROW(GraspWorld(0.0, {bad}, g, Eigen::Isometry3d::Identity()), std::invalid_argument);
  GripperBodies no_force = g;
  no_force.finger_force_n = 0.0;
  EXPECT_THROW(GraspWorld(0.0, {box()}, no_force, Eigen::Isometry3d::Identity()), std::invalid_argument);
  GraspWorld world(0.0, {box()}, g, Eigen::Isometry3d::Identity());
  EXPECT_THROW(run_grasp_trial(world, 3, GraspTrialPoses{}), std::out_of_range);
  world.remove_object(0);
  EXPECT_FALSE(world.present(0));
  EXPECT_THROW(world.object_pose(0), std::out_of_range);
}

}  // namespace
}  // namespace activemap::physics
