// Kinematic bodies driven by World::drive_kinematic (issue 16, the arm's links in the AR
// world): they follow their targets exactly, interpolated evenly over the internal steps
// of the next step() call, with the velocity of that motion, push a dynamic cube out of
// the way (contacts reported), never fall and feel no gravity; bad input throws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "world_fixtures.hpp"

namespace activemap::physics {
namespace {

using test::at;
using test::box_hull;

constexpr double kH = 1.0 / 240;  // WorldConfig's default fixed step, s

double pose_error(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  return (A.matrix() - B.matrix()).cwiseAbs().maxCoeff();
}

TEST(WorldKinematic, PushesACubeAlongItsExactPath) {
  // A kinematic 10 cm box (its bottom on the desk) driven in 1 cm steps along +x through
  // where a 5 cm cube rests; each step() of 1/30 s runs 8 internal steps, so the box
  // moves 1.25 mm per internal step: 0.3 m/s.
  World world;
  world.set_desk(test::desk_map().table);
  const Eigen::Isometry3d cube_start = at(0.20, 0.0, 0.025);
  const BodyId cube = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.025)), 500.0, cube_start);
  const BodyId arm = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.05)), 1000.0,
                                            at(0.05, 0.0, 0.05), true);
  // The cube settles on the desk for 4 s: past Bullet's 2 s before a body at rest goes
  // to sleep, so the box must wake it.
  constexpr int kSettle = 960;
  for (int i = 0; i < kSettle; ++i) world.step(kH);
  ASSERT_NEAR(world.T_world_body_latest(cube).translation().x(), 0.20, 1e-3);

  int arm_cube_contacts = 0;
  std::vector<double> arm_speeds_mps;  // the box's velocity seen during the contacts of the drive
  bool driving = true;
  world.on_contact([&](const Contact& c) {
    if (c.a == std::min(arm, cube) && c.b == std::max(arm, cube)) {
      ++arm_cube_contacts;
      if (driving) arm_speeds_mps.push_back(world.linear_velocity(arm).x());
      EXPECT_NEAR(world.linear_velocity(arm).y(), 0.0, 1e-12);
      EXPECT_NEAR(world.angular_velocity(arm).norm(), 0.0, 1e-9);
    }
  });
  Eigen::Isometry3d target = at(0.05, 0.0, 0.05);
  for (int k = 1; k <= 25; ++k) {  // to x = 0.30: its front face at 0.35, past the cube's start
    const Eigen::Isometry3d before = target;
    target = at(0.05 + 0.01 * k, 0.0, 0.05);
    world.drive_kinematic(arm, target);
    world.step(8 * kH);
    ASSERT_EQ(world.internal_steps(), kSettle + 8 * k);
    // Exactly at the target after the call, never pushed back by the cube; the rendered
    // (interpolated) pose lags one internal step: 7/8 of the way.
    EXPECT_LT(pose_error(world.T_world_body_latest(arm), target), 1e-12) << "step " << k;
    Eigen::Isometry3d seven_eighths = target;
    seven_eighths.translation() = before.translation() + 0.875 * (target.translation() - before.translation());
    EXPECT_LT(pose_error(world.T_world_body(arm), seven_eighths), 1e-9) << "step " << k;
    // Arrived: it stands still until the next target.
    EXPECT_EQ(world.linear_velocity(arm).norm(), 0.0);
  }
  driving = false;
  for (int i = 0; i < 240; ++i) world.step(kH);  // the cube comes to rest
  EXPECT_LT(pose_error(world.T_world_body_latest(arm), target), 1e-12);
  EXPECT_GT(arm_cube_contacts, 0);
  EXPECT_FALSE(arm_speeds_mps.empty());
  for (double v : arm_speeds_mps) EXPECT_NEAR(v, 0.01 / 8 / kH, 1e-9);
  const Eigen::Vector3d moved = world.T_world_body_latest(cube).translation() - cube_start.translation();
  EXPECT_GT(moved.norm(), 0.02);
  std::printf("pushed cube: moved %.4f m (x %+.4f, y %+.4f, z %+.4f), %d box-cube contact points\n", moved.norm(),
              moved.x(), moved.y(), moved.z(), arm_cube_contacts);
  // Pushed ahead of the box: its back face at least at the box's front face (x = 0.35).
  EXPECT_GT(world.T_world_body_latest(cube).translation().x(), 0.35 + 0.025 - 2e-3);
  EXPECT_TRUE(world.fallen_bodies().empty());
}

TEST(WorldKinematic, RotationIsTheSlerpWithItsAngularVelocity) {
  // From R0 to R0 * (90 deg about a tilted axis) and 10 cm along y over 4 internal steps:
  // at step i the pose is R0 * (22.5 i deg about the axis), translation i/4 of the way,
  // and the angular velocity is 22.5 deg per step about the axis (in the world frame).
  World world;
  world.set_desk(test::desk_map().table);
  // A dynamic cube resting on the desk makes contacts each internal step: the callback
  // looks at the driven body after every one of them.
  world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.02)), 500.0, at(-1.0, 0.0, 0.02));
  Eigen::Isometry3d start = at(0.1, 0.2, 0.5);
  start.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, -1.0, 0.3).normalized()).toRotationMatrix();
  // An off-centre compound: the centre of mass is not the model origin.
  VirtualBodyShape l;
  const Eigen::Vector3d h(0.01, 0.01, 0.01);
  l.boxes = {{at(0, 0, 0), h}, {at(0.02, 0, 0), h}, {at(0, 0.02, 0), h}};
  const BodyId link = world.add_virtual_body(l, 1000.0, start, true);
  const Eigen::Vector3d axis_model = Eigen::Vector3d(1, 1, 1).normalized();
  const double angle = M_PI / 2;
  Eigen::Isometry3d target = start;
  target.linear() = start.linear() * Eigen::AngleAxisd(angle, axis_model).toRotationMatrix();
  target.translation() += Eigen::Vector3d(0.0, 0.1, 0.0);
  auto expected_at = [&](double s) {
    Eigen::Isometry3d T = start;
    T.linear() = start.linear() * Eigen::AngleAxisd(s * angle, axis_model).toRotationMatrix();
    T.translation() = start.translation() + s * Eigen::Vector3d(0.0, 0.1, 0.0);
    return T;
  };
  std::vector<Eigen::Isometry3d> seen;
  std::vector<Eigen::Vector3d> angular;
  long last_step = -1;
  world.on_contact([&](const Contact&) {
    if (world.internal_steps() == last_step) return;
    last_step = world.internal_steps();
    seen.push_back(world.T_world_body_latest(link));
    angular.push_back(world.angular_velocity(link));
  });
  for (int i = 0; i < 10; ++i) world.step(kH);  // the cube touches down
  seen.clear();
  angular.clear();
  world.drive_kinematic(link, target);
  world.step(4 * kH);
  ASSERT_EQ(seen.size(), 4u);
  const Eigen::Vector3d omega_world = (start.linear() * axis_model) * (angle / 4 / kH);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(pose_error(seen[i], expected_at((i + 1) / 4.0)), 1e-9) << "internal step " << i + 1;
    EXPECT_NEAR((angular[i] - omega_world).norm(), 0.0, 1e-6 * omega_world.norm()) << "internal step " << i + 1;
  }
  EXPECT_LT(pose_error(world.T_world_body_latest(link), target), 1e-12);
  EXPECT_LT(pose_error(world.T_world_body(link), expected_at(0.75)), 1e-9);
  EXPECT_EQ(world.angular_velocity(link).norm(), 0.0);
}

TEST(WorldKinematic, BadCallsThrow) {
  World world;
  world.set_desk(test::desk_map().table);
  const BodyId dynamic = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.02)), 500.0, at(0, 0, 0.02));
  const BodyId kinematic = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.02)), 500.0, at(0, 0, 1), true);
  EXPECT_THROW(world.drive_kinematic(dynamic, at(0, 0, 0.5)), std::invalid_argument);
  EXPECT_THROW(world.drive_kinematic(kDeskId, at(0, 0, 0.5)), std::invalid_argument);
  EXPECT_THROW(world.drive_kinematic(99, at(0, 0, 0.5)), std::out_of_range);
  EXPECT_THROW(world.drive_kinematic(kinematic, at(0, std::numeric_limits<double>::quiet_NaN(), 0.5)),
               std::invalid_argument);
  Eigen::Isometry3d scaled = at(0, 0, 0.5);
  scaled.linear() *= 2.0;
  EXPECT_THROW(world.drive_kinematic(kinematic, scaled), std::invalid_argument);
  // Nothing was changed by the bad calls.
  world.step(kH);
  EXPECT_LT(pose_error(world.T_world_body_latest(kinematic), at(0, 0, 1)), 1e-12);
}

TEST(WorldKinematic, StepWithoutInternalStepsKeepsTheTargetPending) {
  World world;
  const BodyId k = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.02)), 500.0, at(0, 0, 0.5), true);
  world.drive_kinematic(k, at(0.3, 0, 0.5));  // replaced before any step
  world.drive_kinematic(k, at(0.1, 0, 0.5));
  world.step(0.4 * kH);
  ASSERT_EQ(world.internal_steps(), 0);
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(0, 0, 0.5)), 1e-12);
  world.step(0.4 * kH);
  ASSERT_EQ(world.internal_steps(), 0);
  world.step(0.4 * kH);  // 1.2 steps accumulated: one internal step, the whole motion
  ASSERT_EQ(world.internal_steps(), 1);
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(0.1, 0, 0.5)), 1e-12);
  // No new target: it stays.
  world.step(3 * kH);
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(0.1, 0, 0.5)), 1e-12);
  EXPECT_EQ(world.linear_velocity(k).norm(), 0.0);
  // A teleport cancels a pending target.
  world.drive_kinematic(k, at(0.5, 0, 0.5));
  world.set_body_pose(k, at(-0.2, 0, 0.5));
  world.step(kH);
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(-0.2, 0, 0.5)), 1e-12);
}

TEST(WorldKinematic, NeverFallsAndFeelsNoGravity) {
  World world;
  world.set_desk(test::desk_map().table);
  const BodyId k = world.add_virtual_body(box_hull(Eigen::Vector3d::Constant(0.02)), 500.0, at(0, 0, 0.5), true);
  for (int i = 0; i < 240; ++i) world.step(kH);
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(0, 0, 0.5)), 1e-12);
  // Driven far below the desk (past fall_depth_m): still there, not listed as fallen.
  world.drive_kinematic(k, at(0, 0, -3.0));
  world.step(2 * kH);
  EXPECT_TRUE(world.fallen_bodies().empty());
  ASSERT_TRUE(world.has_body(k));
  EXPECT_LT(pose_error(world.T_world_body_latest(k), at(0, 0, -3.0)), 1e-12);
  EXPECT_EQ(world.kinetic_energy_J(), 0.0);
}

}  // namespace
}  // namespace activemap::physics
