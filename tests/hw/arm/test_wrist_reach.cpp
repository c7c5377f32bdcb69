// The wrist reach bound: never rejects a reachable pose, rejects poses IK cannot reach, and
// candidate views with it are the views without it.
#include <gtest/gtest.h>

#include <random>

#include "activemap/hw/arm/candidate_views.hpp"
#include "activemap/hw/arm/wrist_reach.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using test::mico;

TEST(WristReach, NeverRejectsAPoseTheArmReaches) {
  const ArmModel& m = mico();
  const WristReach wrist(m);
  ASSERT_TRUE(wrist.enabled());
  std::mt19937_64 rng(3);
  for (int i = 0; i < 2000; ++i) {
    const JointVector q = m.random_within_limits(rng);
    EXPECT_FALSE(wrist.certainly_unreachable(m.T_world_camera(q), 0.0)) << i;
  }
}

TEST(WristReach, WhatItRejectsIkCannotReach) {
  const ArmModel& m = mico();
  const WristReach wrist(m);
  IkOptions o;
  o.random_restarts = 32;
  InverseKinematics ik(m, o);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.9, 0.9), h(-0.3, 0.9);
  int rejected = 0, passed = 0;
  for (int i = 0; i < 400; ++i) {
    slam::Isometry3 T;
    const Eigen::Vector3d eye(u(rng), u(rng), h(rng)), target(u(rng), u(rng), h(rng) * 0.2);
    if (!slam::camera_look_at(eye, target, &T)) continue;
    if (!wrist.certainly_unreachable(T)) {
      ++passed;
      continue;
    }
    if (++rejected > 40) continue;  // IK with 33 attempts on 40 of them
    EXPECT_FALSE(ik.reach_camera_pose(T, m.home()).ok) << "eye " << eye.transpose();
  }
  EXPECT_GE(rejected, 20);
  EXPECT_GE(passed, 20);
}

void expect_same_views(const std::vector<CandidateView>& a, const std::vector<CandidateView>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].q, b[i].q) << i;
    EXPECT_TRUE(a[i].T_world_camera.matrix() == b[i].T_world_camera.matrix()) << i;
    EXPECT_EQ(a[i].azimuth_rad, b[i].azimuth_rad) << i;
    EXPECT_EQ(a[i].joint_distance, b[i].joint_distance) << i;
  }
}

TEST(WristReach, CandidateViewsAreTheSameWithAndWithoutIt) {
  const ArmModel& m = mico();
  ArmCollision collision(m);
  Obstacle box;
  box.size = {0.08, 0.06, 0.10};
  box.T_world_obstacle.translation() = Eigen::Vector3d(0.35, 0.0, 0.05);
  collision.set_scene({true, 0.0, {box}});
  InverseKinematics ik(m);
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(0.35, 0.0, 0.05), Eigen::Vector3d(0.6, 0.3, 0.0)}) {
    for (bool random : {false, true}) {
      ViewSamplingOptions o;
      o.random = random;
      o.random_samples = 150;
      CandidateStats with_stats, without_stats;
      const auto with = sample_candidate_views(ik, collision, target, m.home(), o, &with_stats);
      o.wrist_prefilter = false;
      const auto without = sample_candidate_views(ik, collision, target, m.home(), o, &without_stats);
      expect_same_views(with, without);
      EXPECT_EQ(with_stats.unreachable, without_stats.unreachable);
      EXPECT_EQ(with_stats.colliding, without_stats.colliding);
      EXPECT_EQ(with_stats.kept, without_stats.kept);
      std::printf("target %.2f %.2f random %d: %d sampled, %d unreachable, %d kept\n", target.x(), target.y(),
                  random, with_stats.sampled, with_stats.unreachable, with_stats.kept);
    }
  }
}

}  // namespace
}  // namespace activemap::hw::arm
