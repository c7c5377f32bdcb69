// Trajectory metrics against independently known answers.
#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/eval/trajectory_metrics.hpp"

using namespace activemap::slam;
using namespace activemap::slam::eval;

TEST(TrajectoryMetrics, UmeyamaRecoversAKnownTransform) {
  const Isometry3 T = pose_from_xyz_rpy({0.5, -1.0, 2.0}, {0.3, -0.2, 1.4});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Eigen::Vector3d> src, dst;
  for (int i = 0; i < 20; ++i) {
    src.emplace_back(u(rng), u(rng), u(rng));
    dst.push_back(T * src.back());
  }
  const auto A = align_rigid(src, dst);
  ASSERT_TRUE(A);
  EXPECT_TRUE(A->isApprox(T, 1e-9));
}

TEST(TrajectoryMetrics, DegenerateAlignmentIsRefused) {
  std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_FALSE(align_rigid(line, line));
  EXPECT_FALSE(align_rigid({{0, 0, 0}}, {{0, 0, 0}}));
}

TEST(TrajectoryMetrics, InterpolationIsLinearAndBounded) {
  std::vector<StampedPose> truth(2);
  truth[0].t = 1.0;
  truth[1].t = 1.02;
  truth[1].T.translation() = Eigen::Vector3d(0.02, 0, 0);
  truth[1].T.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto m = interpolate_pose(truth, 1.005);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->translation().x(), 0.005, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(m->rotation()).angle(), 0.05, 1e-9);
  EXPECT_FALSE(interpolate_pose(truth, 0.99));
  EXPECT_FALSE(interpolate_pose(truth, 1.03));
  EXPECT_FALSE(interpolate_pose(truth, 1.01, 0.01));  // gap too large
}

TEST(TrajectoryMetrics, AteOfARigidlyMovedTrajectoryIsZeroAlignedOnly) {
  const Isometry3 G = pose_from_xyz_rpy({1, 2, 3}, {0.1, 0.2, 0.3});
  std::vector<StampedPose> truth, est;
  for (int i = 0; i < 50; ++i) {
    StampedPose p;
    p.t = 0.01 * i;
    p.T = pose_from_xyz_rpy({std::sin(0.1 * i), 0.02 * i, std::cos(0.2 * i)}, {0, 0.01 * i, 0});
    truth.push_back(p);
    if (i % 2 == 0) est.push_back({p.t + 0.003, G * interpolate_pose(truth, p.t).value()});
  }
  // est at t + 3 ms is the truth at t: interpolate the truth there instead.
  for (auto& e : est) e.T = G * interpolate_pose(truth, e.t).value_or(Isometry3::Identity());
  est.push_back({1.0, Isometry3::Identity()});  // after the truth ends: dropped
  const auto pair = associate(est, truth);
  EXPECT_EQ(pair.estimate.size(), est.size() - 1);  // the last estimate is past the truth
  const auto e = trajectory_errors(pair);
  EXPECT_NEAR(e.ate_rmse_m, 0.0, 1e-9);
  EXPECT_GT(e.ate_unaligned_rmse_m, 1.0);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0.0, 1e-9);
  EXPECT_TRUE(e.T_truth_estimate.isApprox(G.inverse(), 1e-7));
}

TEST(TrajectoryMetrics, KnownOffsetsGiveKnownErrors) {
  // Estimate = truth + 1 cm along z, sign + on two opposite corners of a unit square and -
  // on the other two (not a tilt): no rigid alignment removes it, ATE = 1 cm; consecutive
  // offsets differ by 2 cm or 0 alternately.
  TrajectoryPair p;
  for (int i = 0; i < 40; ++i) {
    StampedPose g;
    g.t = i;
    g.T.translation() = Eigen::Vector3d((i % 4) < 2 ? 0 : 1, (i % 2) ? 1 : 0, 0);
    StampedPose e = g;
    e.T.translation().z() += (i % 4 == 0 || i % 4 == 3) ? 0.01 : -0.01;
    p.truth.push_back(g);
    p.estimate.push_back(e);
  }
  const auto e = trajectory_errors(p);
  EXPECT_NEAR(e.ate_rmse_m, 0.01, 1e-6);
  EXPECT_NEAR(e.ate_unaligned_rmse_m, 0.01, 1e-9);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0.02 * std::sqrt(20.0 / 39.0), 1e-9);  // 20 of the 39 steps move by 2 cm
}
