// The simulated arm: executes paths, noisy encoder readings, the FK odometry prior.
#include <gtest/gtest.h>

#include "activemap/hw/arm/sim_arm.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw {
namespace {
using arm::JointVector;
using arm::test::mico;

TEST(SimArm, ReadingsAreNoisyJointsAndTheirForwardKinematics) {
  SimArm a(mico(), mico().home(), 0.001, 42);
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int k = 0; k < 500; ++k) {
    const ArmSample s = a.read();
    EXPECT_EQ(mico().distance(s.q_commanded, a.true_joints()), 0.0);  // the simulated arm follows its setpoint
    const JointVector e = mico().delta(a.true_joints(), s.q);
    for (Eigen::Index i = 0; i < e.size(); ++i, ++n) {
      sum += e[i];
      sum2 += e[i] * e[i];
    }
    EXPECT_LT((s.T_world_camera.matrix() - mico().T_world_camera(s.q).matrix()).norm(), 1e-12);
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 2e-4);
  EXPECT_NEAR(sigma, 0.001, 1e-4);
}

TEST(SimArm, SameSeedSameReadings) {
  SimArm a(mico(), mico().home(), 0.0005, 7), b(mico(), mico().home(), 0.0005, 7), c(mico(), mico().home(), 0.0005, 8);
  const ArmSample sa = a.read(), sb = b.read(), sc = c.read();
  EXPECT_EQ((sa.q - sb.q).norm(), 0.0);
  EXPECT_GT((sa.q - sc.q).norm(), 0.0);
}

TEST(SimArm, ExecutesAPathAndCapturesFramesOnTheWay) {
  SimArm a(mico(), mico().home(), 0.0005, 1);
  JointVector goal = mico().home();
  goal[0] += 0.6;
  goal[3] -= 0.4;
  const arm::PathResult p = arm::plan_joint_path(mico(), nullptr, mico().home(), mico().wrap(goal));
  ASSERT_TRUE(p.ok) << p.why;
  std::vector<ArmSample> frames;
  const ExecuteResult r = a.execute(p.path, [&](const ArmSample& s) {
    frames.push_back(s);
    // While a sample's callback runs, the arm is at that sample (a simulated camera renders there).
    EXPECT_EQ(mico().distance(a.true_joints(), s.q_commanded), 0.0);
    EXPECT_EQ(a.time_s(), s.t_s);
  }, 0.25);
  ASSERT_TRUE(r.ok) << r.why;
  const int expected = 2 + static_cast<int>(std::ceil(p.path.duration_s() / 0.25 - 1e-9)) - 1;
  EXPECT_EQ(r.samples, expected);
  EXPECT_EQ(static_cast<int>(frames.size()), r.samples);
  for (size_t i = 1; i < frames.size(); ++i) EXPECT_GT(frames[i].t_s, frames[i - 1].t_s);
  EXPECT_LT(mico().distance(frames.back().q_commanded, mico().wrap(goal)), 1e-12);
  EXPECT_LT(mico().distance(a.true_joints(), mico().wrap(goal)), 1e-12);
  EXPECT_NEAR(a.time_s(), p.path.duration_s(), 1e-12);
  // The reported camera pose is within a few mm of the truth (0.5 mrad encoder noise).
  const ArmSample s = a.read();
  EXPECT_LT(arm::position_error_m(s.T_world_camera, a.true_T_world_camera()), 0.005);
}

TEST(SimArm, RefusesAPathThatStartsElsewhere) {
  SimArm a(mico(), mico().home(), 0.0, 1);
  JointVector start = mico().home();
  start[0] += 0.5;
  const arm::PathResult p = arm::plan_joint_path(mico(), nullptr, start, mico().home());
  ASSERT_TRUE(p.ok);
  const ExecuteResult r = a.execute(p.path);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.why.find("starts"), std::string::npos);
}

}  // namespace
}  // namespace activemap::hw
