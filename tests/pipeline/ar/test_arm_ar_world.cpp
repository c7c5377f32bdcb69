// The AR physics world with the arm (pipeline::ArmArWorld, issue 16), on cases whose answer
// is known without the code under test:
//   - a virtual box on the desk in the way of the hand, which sweeps over the desk at 4 cm
//     by a turn of the base joint, is pushed (its final pose more than 2 cm from its start),
//     a contact with an arm link is reported, and the arm's bodies are where forward
//     kinematics of the commanded joints puts them (the arm is kinematic: never pushed back);
//   - the lift test: a virtual box resting on a real box; the real box is lifted in the hand
//     and taken away (a pick puts it away): the virtual box ends on the desk.
#include <gtest/gtest.h>

#include <numbers>

#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/pipeline/arm_ar_world.hpp"
#include "grasp_test_util.hpp"

namespace activemap::pipeline {
namespace {

using hw::grasp::test::mico;

physics::VirtualBodyShape cube(double half_m) {
  physics::VirtualBodyShape s;
  s.boxes.push_back({Eigen::Isometry3d::Identity(), Eigen::Vector3d::Constant(half_m)});
  return s;
}

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

slam::ObjectMap empty_desk() {
  slam::ObjectMap m;
  m.table.normal = Eigen::Vector3d::UnitZ();
  m.table.d = 0.0;
  return m;
}

// Joints with the fingertips 4 cm above the desk at (x, y), the hand pointing down and its
// fingers spread along world y (the sweep's direction: the leading finger meets the box).
hw::arm::JointVector hand_low_at(double x, double y, const hw::arm::JointVector& seed) {
  hw::arm::InverseKinematics ik(mico());
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.04);
  const hw::arm::IkResult r = ik.solve_base_ee(mico().T_world_base().inverse() * T, seed);
  EXPECT_TRUE(r.ok) << r.why;
  return r.q;
}

TEST(ArmArWorld, AVirtualBoxInTheHandsWayIsPushedAndTheArmKeepsItsPath) {
  const hw::arm::JointVector q0 = hand_low_at(0.40, -0.12, mico().home());
  const hw::arm::JointVector q1 = hand_low_at(0.40, 0.12, q0);  // the same arm configuration
  ArmArWorld ar(mico(), q0);
  ar.world().sync_map(empty_desk());
  // The sweep: the joints go linearly from q0 to q1 (the hand low over the desk from
  // y = -0.12 to y = +0.12); the box stands where the hand is half-way.
  const Eigen::Vector3d middle = mico().T_world_ee(hw::arm::interpolate(mico(), q0, q1, 0.5)).translation();
  ASSERT_LT(middle.z(), 0.07) << "the hand stays low";
  const Eigen::Vector3d box_start(middle.x(), middle.y(), 0.025);
  const physics::BodyId box = ar.world().add_virtual_body(cube(0.025), 300.0, at(box_start));
  std::set<std::string> links;
  ar.world().on_contact([&](const physics::Contact& c) {
    for (physics::BodyId id : {c.a, c.b})
      if (ar.is_arm_body(id) && (c.a == box || c.b == box)) links.insert(ar.arm_body_name(id));
  });
  hw::arm::JointVector q = q0;
  const int frames = 90;  // 3 s at 30 fps
  for (int k = 1; k <= frames; ++k) {
    q = hw::arm::interpolate(mico(), q0, q1, static_cast<double>(k) / frames);
    ar.update(q, empty_desk(), std::nullopt, 1.0 / 30.0);
  }
  for (int k = 0; k < 30; ++k) ar.update(q, empty_desk(), std::nullopt, 1.0 / 30.0);  // settle
  ASSERT_TRUE(ar.world().has_body(box));
  const Eigen::Vector3d box_end = ar.world().T_world_body_latest(box).translation();
  EXPECT_GT((box_end - box_start).norm(), 0.02) << "pushed by the hand";
  EXPECT_FALSE(links.empty()) << "a contact with an arm link";
  const std::vector<slam::Isometry3> fk = hw::arm::T_world_link_meshes(mico(), ar.link_meshes(), q);
  for (size_t i = 0; i < fk.size(); ++i) {
    const Eigen::Isometry3d T = ar.world().T_world_body_latest(ar.arm_bodies()[i]);
    EXPECT_LT((T.translation() - fk[i].translation()).norm(), 1e-6) << ar.link_meshes()[i].link;
    EXPECT_LT(Eigen::AngleAxisd(T.linear().transpose() * fk[i].linear()).angle(), 1e-6) << ar.link_meshes()[i].link;
  }
}

TEST(ArmArWorld, AVirtualBoxOnALiftedRealBoxEndsOnTheDeskWhenTheBoxIsTakenAway) {
  ArmArWorld ar(mico(), mico().home());
  slam::ObjectMap map = empty_desk();
  slam::MapObject real;
  real.id = 3;
  real.class_name = "box";
  real.shape = slam::ObjectShape::cuboid;
  real.centre = {0.45, 0.0, 0.05};
  real.half_extents = {0.04, 0.04, 0.05};
  map.objects = {real};
  const double half = 0.02;
  const physics::BodyId model = ar.world().add_virtual_body(cube(half), 300.0, at({0.45, 0.0, 0.1 + half + 0.001}));
  for (int k = 0; k < 30; ++k) ar.update(mico().home(), map, std::nullopt, 1.0 / 30.0);  // rests on the box
  EXPECT_NEAR(ar.world().T_world_body_latest(model).translation().z(), 0.1 + half, 0.003);
  // In the hand: up by 12 cm over 1.5 s, then 15 cm along y over 1.5 s.
  slam::MapObject held = real;
  for (int k = 1; k <= 45; ++k) {
    held.centre = real.centre + Eigen::Vector3d(0, 0, 0.12 * k / 45.0);
    ar.update(mico().home(), map, held, 1.0 / 30.0);
  }
  EXPECT_GT(ar.world().T_world_body_latest(model).translation().z(), 0.2) << "it rides up on the box";
  for (int k = 1; k <= 45; ++k) {
    held.centre = real.centre + Eigen::Vector3d(0, 0.15 * k / 45.0, 0.12);
    ar.update(mico().home(), map, held, 1.0 / 30.0);
  }
  // Put away: the box leaves the map and the hand.
  map.objects.clear();
  for (int k = 0; k < 90; ++k) ar.update(mico().home(), map, std::nullopt, 1.0 / 30.0);
  ASSERT_TRUE(ar.world().has_body(model));
  const Eigen::Isometry3d T = ar.world().T_world_body_latest(model);
  double lowest = 1e9;
  for (double sx : {-half, half})
    for (double sy : {-half, half})
      for (double sz : {-half, half}) lowest = std::min(lowest, (T * Eigen::Vector3d(sx, sy, sz)).z());
  EXPECT_LT(std::abs(lowest), 0.01) << "the model's lowest point is on the desk";
  EXPECT_FALSE(ar.held_body().has_value());
}

}  // namespace
}  // namespace activemap::pipeline
