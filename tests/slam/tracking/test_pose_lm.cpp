// The written-out Levenberg-Marquardt pose refinement (pose_lm.hpp) against the Ceres
// problem of the same cost (RefineOptions::solver = kCeres): same pose, same inliers, on
// synthetic correspondences with outliers, with and without depth, with an odometry prior
// and with a rank-deficient information prior; and its rotation Jacobian against numeric
// differentiation.
#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/tracking/pose_lm.hpp"
#include "activemap/slam/tracking/pose_refiner.hpp"

using namespace activemap::slam;
using namespace activemap::slam::tracking;

namespace {
struct Problem {
  Isometry3 T_true, T_start;
  std::vector<PoseCorrespondence> c;
};

// n points 0.6-2.5 m in front of the camera, pixel noise, a share of outliers (random
// pixels), depth on every other point (with 1 cm noise), the start perturbed.
Problem make(int n, double noise_px, double outliers, uint32_t seed) {
  Problem p;
  p.T_true = pose_from_xyz_rpy({0.3, -0.2, 0.1}, {0.3, -0.2, 0.5});
  const PinholeCamera K;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), z(0.6, 2.5), U(0, 640), V(0, 480);
  std::normal_distribution<double> g(0, noise_px), gz(0, 0.01);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d X_c(u(rng) * 0.7, u(rng) * 0.5, z(rng));
    Eigen::Vector2d px = *K.project(X_c) + Eigen::Vector2d(g(rng), g(rng));
    if (i < outliers * n) px = {U(rng), V(rng)};
    const double d = i % 2 == 0 ? X_c.z() + gz(rng) : 0.0;
    p.c.push_back({p.T_true * X_c, px, d, std::pow(1.2, i % 4)});
  }
  p.T_start = p.T_true * pose_from_xyz_rpy({0.02, -0.015, 0.01}, {0.01, -0.02, 0.015});
  return p;
}

double dpos(const Isometry3& a, const Isometry3& b) { return (a.translation() - b.translation()).norm(); }
double drot(const Isometry3& a, const Isometry3& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

RefineResult solve(const Problem& p, PoseSolver solver, const OdometryPrior* prior = nullptr,
                   const InformationPrior* depth = nullptr, bool use_depth = true) {
  RefineOptions o;
  o.solver = solver;
  o.use_depth = use_depth;
  return refine_pose(p.c, PinholeCamera{}, p.T_start, prior, o, depth);
}

// Both stop at a relative cost decrease of 1e-6 (Ceres' function tolerance), so they agree
// to a few micrometres / microradians, not to the last digit.
void expect_same(const RefineResult& lm, const RefineResult& ceres) {
  EXPECT_LT(dpos(lm.T_world_camera, ceres.T_world_camera), 1e-5);
  EXPECT_LT(drot(lm.T_world_camera, ceres.T_world_camera), 1e-5);
  EXPECT_EQ(lm.inliers, ceres.inliers);
  EXPECT_EQ(lm.inlier, ceres.inlier);
}
}  // namespace

TEST(PoseLm, AgreesWithCeresWithDepthAndOutliers) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Problem p = make(400, 0.8, 0.25, seed);
    const RefineResult lm = solve(p, PoseSolver::kLevenbergMarquardt);
    const RefineResult ceres = solve(p, PoseSolver::kCeres);
    expect_same(lm, ceres);
    EXPECT_LT(dpos(lm.T_world_camera, p.T_true), 0.003);
    EXPECT_GE(lm.inliers, 250);
    EXPECT_LE(lm.inliers, 320);  // most of the 100 outliers flagged
  }
}

TEST(PoseLm, AgreesWithCeresWithoutDepth) {
  const Problem p = make(300, 0.5, 0.2, 4);
  expect_same(solve(p, PoseSolver::kLevenbergMarquardt, nullptr, nullptr, false),
              solve(p, PoseSolver::kCeres, nullptr, nullptr, false));
}

TEST(PoseLm, AgreesWithCeresWithAnOdometryPrior) {
  const Problem p = make(60, 1.0, 0.1, 5);
  OdometryPrior prior;
  prior.T_world_camera = p.T_true * pose_from_xyz_rpy({0.004, 0.0, -0.003}, {0.002, 0.001, 0.0});
  prior.covariance.setZero();
  prior.covariance.diagonal() << 1e-5, 2e-5, 1e-5, 4e-6, 4e-6, 9e-6;
  const RefineResult lm = solve(p, PoseSolver::kLevenbergMarquardt, &prior);
  expect_same(lm, solve(p, PoseSolver::kCeres, &prior));
  // The prior pulls: the pose differs from the features-only answer.
  EXPECT_GT(dpos(lm.T_world_camera, solve(p, PoseSolver::kLevenbergMarquardt).T_world_camera), 1e-4);
}

TEST(PoseLm, AgreesWithCeresWithARankDeficientInformationPrior) {
  // A depth alignment that fixes only the translation along z and the rotations about x, y
  // (a plane facing the camera), far from the features' answer.
  const Problem p = make(80, 0.8, 0.1, 6);
  InformationPrior depth;
  depth.T_world_camera = p.T_true * pose_from_xyz_rpy({0.0, 0.0, 0.01}, {0.004, -0.003, 0.0});
  depth.information.setZero();
  depth.information(0, 0) = 4e5;
  depth.information(1, 1) = 4e5;
  depth.information(5, 5) = 2e6;
  expect_same(solve(p, PoseSolver::kLevenbergMarquardt, nullptr, &depth), solve(p, PoseSolver::kCeres, nullptr, &depth));
}

TEST(PoseLm, PriorAloneFarFromTheStart) {
  OdometryPrior prior;
  prior.T_world_camera = pose_from_xyz_rpy({1, 2, 3}, {0.4, -0.9, 2.5});
  RefineOptions o;
  const RefineResult r = refine_pose({}, PinholeCamera{}, Isometry3::Identity(), &prior, o);
  EXPECT_LT(dpos(r.T_world_camera, prior.T_world_camera), 1e-6);
  EXPECT_LT(drot(r.T_world_camera, prior.T_world_camera), 1e-6);
}

TEST(PoseLm, DecreasesTheCostWithinTheIterationLimit) {
  const Problem p = make(200, 0.8, 0.2, 7);
  RefineOptions o;
  o.iterations = 5;
  PoseLmReport rep;
  const Isometry3 T = minimise_pose_lm(p.c, {}, PinholeCamera{}, p.T_start, nullptr, nullptr, o, &rep);
  EXPECT_GE(rep.iterations, 1);
  EXPECT_LE(rep.iterations, 5);
  EXPECT_LT(rep.final_cost, 0.9 * rep.initial_cost);  // the 40 outliers keep most of it (Huber)
  EXPECT_LT(dpos(T, p.T_true), dpos(p.T_start, p.T_true));
  // Nothing to minimise: the start comes back.
  EXPECT_TRUE(minimise_pose_lm({}, {}, PinholeCamera{}, p.T_start, nullptr, nullptr, o).isApprox(p.T_start));
}

TEST(PoseLm, RightJacobianInverseMatchesNumericDifferentiation) {
  for (const Eigen::Vector3d& phi : {Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1e-6, 2e-6, -1e-6),
                                    Eigen::Vector3d(-1.2, 0.8, 1.9)}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
    const Eigen::Matrix3d J = right_jacobian_inverse(rotation_log(R));
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix3d Rp = R * Eigen::AngleAxisd(h, Eigen::Vector3d::Unit(k)).toRotationMatrix();
      const Eigen::Matrix3d Rm = R * Eigen::AngleAxisd(-h, Eigen::Vector3d::Unit(k)).toRotationMatrix();
      const Eigen::Vector3d num = (rotation_log(Rp) - rotation_log(Rm)) / (2 * h);
      EXPECT_LT((num - J.col(k)).norm(), 1e-5) << "column " << k << " at |phi| " << phi.norm();
    }
  }
}
