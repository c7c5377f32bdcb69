// Forward kinematics against transforms written out by hand from the URDF's numbers.
#include <gtest/gtest.h>

#include <numbers>

#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using slam::Isometry3;
using test::mico;
constexpr double kPi = std::numbers::pi;

// URDF <origin xyz rpy>: T = Trans(xyz) * Rz(y) Ry(p) Rx(r).
Isometry3 origin(double x, double y, double z, double r, double p, double yaw) {
  return slam::pose_from_xyz_rpy({x, y, z}, {r, p, yaw});
}
Isometry3 rot_z(double q) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(q, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// The MICO's joints 1..6 and the end-effector mount, copied from the URDF; every axis is z.
std::vector<Isometry3> hand_link_poses(const JointVector& q) {
  const Isometry3 origins[6] = {
      origin(0, 0, 0.15675, 0, kPi, 0),             origin(0, 0.0016, -0.11875, -kPi / 2, 0, kPi),
      origin(0, -0.290, 0, 0, kPi, 0),              origin(0, 0.1231, -0.0086, -kPi / 2, 0, kPi),
      origin(0, -0.03703, -0.06414, kPi / 3, 0, kPi), origin(0, -0.03703, -0.06414, kPi / 3, 0, kPi)};
  std::vector<Isometry3> out;  // link_1 .. link_6, end effector
  Isometry3 T = Isometry3::Identity();
  for (int i = 0; i < 6; ++i) {
    T = T * origins[i] * rot_z(q[i]);
    out.push_back(T);
  }
  out.push_back(T * origin(0, 0, -0.16, kPi, 0, kPi / 2));
  return out;
}

void expect_pose_near(const Isometry3& a, const Isometry3& b, const std::string& what) {
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << what;
  EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << what;
}

TEST(ForwardKinematics, MatchesTheUrdfWrittenOutByHand) {
  const ArmModel& m = mico();
  std::vector<JointVector> qs;
  JointVector q(6);
  q << 0, 0, 0, 0, 0, 0;
  qs.push_back(q);
  qs.push_back(m.home());
  q << kPi / 2, kPi, kPi, 0, 0, 0;
  qs.push_back(q);
  q << -1.0, 2.0, 1.5, 0.5, -2.0, 3.0;
  qs.push_back(q);
  const char* names[7] = {"m1n6s200_link_1", "m1n6s200_link_2", "m1n6s200_link_3", "m1n6s200_link_4",
                          "m1n6s200_link_5", "m1n6s200_link_6", "m1n6s200_end_effector"};
  for (const auto& qq : qs) {
    const auto expected = hand_link_poses(qq);
    const auto links = m.T_base_links(qq);
    for (int i = 0; i < 7; ++i)
      expect_pose_near(links[static_cast<size_t>(m.link_index(names[i]))], expected[static_cast<size_t>(i)], names[i]);
    expect_pose_near(m.T_base_ee(qq), expected[6], "ee");
  }
}

TEST(ForwardKinematics, LinkLengthsAreKinovasDhValues) {
  // Kinova's MICO values: D1 = 0.2755 (base to shoulder), D2 = 0.2900 (upper arm),
  // D3 = 0.1233 (forearm), independent of the joints.
  const ArmModel& m = mico();
  std::mt19937_64 rng(5);
  for (int k = 0; k < 5; ++k) {
    const auto links = m.T_base_links(m.random_within_limits(rng));
    auto p = [&](const char* n) { return links[static_cast<size_t>(m.link_index(n))].translation(); };
    EXPECT_NEAR(p("m1n6s200_link_2").z(), 0.2755, 1e-9);
    EXPECT_NEAR((p("m1n6s200_link_3") - p("m1n6s200_link_2")).norm(), 0.2900, 1e-9);
    EXPECT_NEAR((p("m1n6s200_link_4") - p("m1n6s200_link_3")).norm(), 0.1233, 5e-4);
  }
}

TEST(ForwardKinematics, AtZeroTheShoulderSitsAboveTheBase) {
  // q = 0, by hand: link_1 = (0, 0, 0.15675) flipped about y; link_2 = link_1 + Ry(pi) *
  // (0, 0.0016, -0.11875) = (0, 0.0016, 0.2755).
  const auto links = mico().T_base_links(JointVector::Zero(6));
  const auto& m = mico();
  EXPECT_LT((links[static_cast<size_t>(m.link_index("m1n6s200_link_1"))].translation() -
             Eigen::Vector3d(0, 0, 0.15675)).norm(), 1e-12);
  EXPECT_LT((links[static_cast<size_t>(m.link_index("m1n6s200_link_2"))].translation() -
             Eigen::Vector3d(0, 0.0016, 0.2755)).norm(), 1e-12);
}

TEST(ForwardKinematics, CameraIsTheEeTimesTheMountAndTheBasePose) {
  ArmModelOptions o;
  o.T_world_base = slam::pose_from_xyz_rpy({0.1, -0.2, 0.05}, {0, 0, 0.3});
  const ArmModel m = ArmModel::load(test::mico_urdf(), o);
  const JointVector q = m.home();
  expect_pose_near(m.T_world_camera(q), o.T_world_base * m.T_base_ee(q) * default_T_ee_camera(), "camera");
  // The default mount looks along the approach axis (ee z).
  EXPECT_LT((m.T_base_camera(q).linear().col(2) - m.T_base_ee(q).linear().col(2)).norm(), 1e-12);
  EXPECT_NEAR(default_T_ee_camera().translation().head<2>().norm(), 0.05, 1e-12);
}

TEST(ForwardKinematics, ContinuousJointsWrapAndRevoluteJointsShiftIntoLimits) {
  const ArmModel& m = mico();
  JointVector q = m.home();
  q[0] += 4 * kPi;
  q[1] -= 2 * kPi;  // outside, but 2 pi away from a valid angle
  const auto in = m.into_limits(q);
  ASSERT_TRUE(in.has_value());
  EXPECT_LT(m.distance(*in, m.home()), 1e-9);
  JointVector bad = m.home();
  bad[1] = 0.2;  // in the gap (0.87 rad is the lower limit)
  EXPECT_FALSE(m.into_limits(bad).has_value());
  JointVector a = JointVector::Zero(6), b = JointVector::Zero(6);
  a[0] = 3.1;
  b[0] = -3.1;
  EXPECT_NEAR(m.delta(a, b)[0], 2 * kPi - 6.2, 1e-12);  // the short way over +-pi
}

}  // namespace
}  // namespace activemap::hw::arm
