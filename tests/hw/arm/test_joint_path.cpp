// Joint-space paths: timing by velocity limits, checks every 2 cm, blocked paths.
#include <gtest/gtest.h>

#include "activemap/hw/arm/joint_path.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using test::mico;
using test::mico_collision;

JointVector goal_from_home() {
  JointVector q = mico().home();
  q[0] += 1.5;  // the base turns: the hand sweeps ~40 cm
  q[4] += 0.3;
  return mico().wrap(q);
}

TEST(JointPath, TimedByTheSlowestJointAndCheckedEveryTwoCentimetres) {
  const ArmModel& m = mico();
  PathOptions o;
  o.velocity_scale = 0.5;
  const PathResult r = plan_joint_path(m, &mico_collision(), m.home(), goal_from_home(), o);
  ASSERT_TRUE(r.ok) << r.why;
  const JointVector d = m.delta(m.home(), goal_from_home());
  double expected = 0.0;
  for (size_t i = 0; i < 6; ++i) expected = std::max(expected, std::abs(d[i]) / (0.5 * m.joints()[i].velocity_limit));
  EXPECT_NEAR(r.path.duration_s(), expected, 1e-9);
  EXPECT_LT(m.distance(r.path.q.front(), m.home()), 1e-12);
  EXPECT_LT(m.distance(r.path.q.back(), goal_from_home()), 1e-12);
  EXPECT_GT(r.path.ee_travel_m, 0.1);
  for (size_t i = 1; i < r.path.q.size(); ++i) {
    const double step = (m.T_base_ee(r.path.q[i]).translation() - m.T_base_ee(r.path.q[i - 1]).translation()).norm();
    EXPECT_LE(step, 0.02 + 0.005) << i;  // 2 cm of travel (measured at 5 mrad joint steps)
    EXPECT_GT(r.path.t_s[i], r.path.t_s[i - 1]);
  }
  // Halfway along, the joints are halfway (linear in joint space).
  const JointVector mid = sample_path(m, r.path, 0.5 * r.path.duration_s());
  EXPECT_LT(m.distance(mid, interpolate(m, m.home(), goal_from_home(), 0.5)), 1e-9);
}

TEST(JointPath, ContinuousJointsTakeTheShortWay) {
  const ArmModel& m = mico();
  JointVector a = m.home(), b = m.home();
  a[5] = 3.0;
  b[5] = -3.0;  // 0.28 rad apart over +-pi, not 6 rad
  const PathResult r = plan_joint_path(m, nullptr, a, b);
  ASSERT_TRUE(r.ok) << r.why;
  EXPECT_NEAR(r.path.duration_s(), (2 * std::numbers::pi - 6.0) / (0.5 * m.joints()[5].velocity_limit), 1e-9);
}

TEST(JointPath, ObstacleOnTheWayBlocksThePath) {
  const ArmModel& m = mico();
  ArmCollision collision(m);
  // A tall box where the hand passes halfway.
  const JointVector mid = interpolate(m, m.home(), goal_from_home(), 0.5);
  Obstacle box;
  box.size = {0.05, 0.05, 0.05};
  box.T_world_obstacle.translation() = m.T_world_ee(mid).translation();
  box.name = "box";
  collision.set_scene({true, 0.0, {box}});
  ASSERT_FALSE(collision.in_collision(m.home()));
  ASSERT_FALSE(collision.in_collision(goal_from_home())) << collision.check(goal_from_home()).str();
  const PathResult r = plan_joint_path(m, &collision, m.home(), goal_from_home());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.collision.second, "box");
  EXPECT_GT(r.blocked_at_s, 0.0);
  EXPECT_NE(r.why.find("box"), std::string::npos) << r.why;
}

TEST(JointPath, GoalOutsideTheLimitsIsRefused) {
  JointVector bad = mico().home();
  bad[2] = 0.1;
  const PathResult r = plan_joint_path(mico(), nullptr, mico().home(), bad);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("limits"), std::string::npos);
}

}  // namespace
}  // namespace activemap::hw::arm
