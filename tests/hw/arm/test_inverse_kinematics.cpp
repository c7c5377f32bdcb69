// IK round trip, reachability, unreachable poses.
#include <gtest/gtest.h>

#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using test::kDeg;
using test::mico;

TEST(InverseKinematics, RoundTripOfRandomJointVectors) {
  // 1000 seeded random joint vectors -> FK camera pose -> IK from another random seed.
  const ArmModel& m = mico();
  InverseKinematics ik(m);
  std::mt19937_64 rng(2024);
  int ok = 0;
  double worst_pos = 0.0, worst_rot = 0.0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const JointVector q = m.random_within_limits(rng);
    const JointVector seed = m.random_within_limits(rng);
    const slam::Isometry3 T = m.T_world_camera(q);
    const IkResult r = ik.solve_world_camera(T, seed);
    if (!r.ok) continue;
    ++ok;
    ASSERT_TRUE(m.within_limits(r.q));
    const slam::Isometry3 T_back = m.T_world_camera(r.q);
    worst_pos = std::max(worst_pos, position_error_m(T, T_back));
    worst_rot = std::max(worst_rot, rotation_error_rad(T, T_back));
  }
  std::printf("IK round trip: %d / %d solved, worst error %.2e mm, %.2e deg\n", ok, n, worst_pos * 1e3,
              worst_rot / kDeg);
  EXPECT_GE(ok, 990);
  EXPECT_LE(worst_pos, 1e-3);
  EXPECT_LE(worst_rot, 0.1 * kDeg);
}

TEST(InverseKinematics, SeedNearTheAnswerReturnsTheClosestSolution) {
  const ArmModel& m = mico();
  InverseKinematics ik(m);
  JointVector q = m.home();
  q[0] += 0.2;
  q[4] -= 0.3;
  const JointVector seed = m.wrap(q + JointVector::Constant(6, 0.05));
  const IkResult r = ik.solve_world_camera(m.T_world_camera(q), seed);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_LT(m.distance(r.q, q), 1e-4);  // the local answer, not another branch
  EXPECT_EQ(r.attempts, 1);
}

TEST(InverseKinematics, DeterministicForTheSameInputs) {
  const ArmModel& m = mico();
  InverseKinematics a(m), b(m);
  std::mt19937_64 rng(9);
  for (int i = 0; i < 20; ++i) {
    const slam::Isometry3 T = m.T_world_camera(m.random_within_limits(rng));
    const JointVector seed = m.random_within_limits(rng);
    const IkResult ra = a.solve_world_camera(T, seed), rb = b.solve_world_camera(T, seed);
    ASSERT_EQ(ra.ok, rb.ok);
    if (ra.ok) {
      EXPECT_EQ((ra.q - rb.q).norm(), 0.0);
    }
  }
}

TEST(InverseKinematics, UnreachablePoseSaysWhy) {
  const ArmModel& m = mico();
  InverseKinematics ik(m);
  slam::Isometry3 far;
  slam::camera_look_at({1.5, 0, 0.3}, {2.0, 0, 0}, &far);
  const IkResult r = ik.solve_world_camera(far, m.home());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("reach"), std::string::npos) << r.why;
  slam::Isometry3 high;  // 40 cm above a point 0.65 m out, looking down: too far for the MICO
  slam::camera_look_at({0.65, 0.25, 0.4}, {0.65, 0.25, 0.0}, &high);
  const IkResult r2 = ik.solve_world_camera(high, m.home());
  EXPECT_FALSE(r2.ok);
  EXPECT_FALSE(r2.why.empty());
}

TEST(InverseKinematics, ReachabilityCheckUsesTwoMillimetresAndHalfADegree) {
  const ArmModel& m = mico();
  const JointVector q = m.home();
  const slam::Isometry3 T = m.T_world_camera(q);
  EXPECT_TRUE(camera_pose_reached(m, q, T));
  slam::Isometry3 off = T;
  off.translation().x() += 0.0015;
  EXPECT_TRUE(camera_pose_reached(m, q, off));
  off.translation().x() += 0.001;
  EXPECT_FALSE(camera_pose_reached(m, q, off));
  slam::Isometry3 turned = T;
  turned.linear() = T.linear() * Eigen::AngleAxisd(0.6 * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_FALSE(camera_pose_reached(m, q, turned));
  InverseKinematics ik(m);
  EXPECT_TRUE(ik.reach_camera_pose(T, m.home()).ok);
}

}  // namespace
}  // namespace activemap::hw::arm
