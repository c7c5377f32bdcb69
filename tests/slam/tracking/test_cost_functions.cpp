// Each Ceres cost functor: its auto-differentiated Jacobian against central numeric
// differentiation, and its residual at a known answer.
#include <gtest/gtest.h>

#include <random>

#include "activemap/slam/tracking/cost_functions.hpp"

using namespace activemap::slam;
using namespace activemap::slam::tracking;

namespace {
// Compares the Jacobians of `cost` at `params` with numeric ones (central differences).
void expect_jacobians_match(const ceres::CostFunction& cost, std::vector<std::vector<double>> params, double tol) {
  const int m = cost.num_residuals();
  const auto& sizes = cost.parameter_block_sizes();
  std::vector<double*> p;
  for (auto& v : params) p.push_back(v.data());
  std::vector<std::vector<double>> J(sizes.size());
  std::vector<double*> Jp;
  for (size_t b = 0; b < sizes.size(); ++b) {
    J[b].resize(static_cast<size_t>(m * sizes[b]));
    Jp.push_back(J[b].data());
  }
  std::vector<double> r(static_cast<size_t>(m)), rp(r), rm(r);
  ASSERT_TRUE(cost.Evaluate(p.data(), r.data(), Jp.data()));
  for (size_t b = 0; b < sizes.size(); ++b)
    for (int k = 0; k < sizes[b]; ++k) {
      const double h = 1e-6, keep = params[b][static_cast<size_t>(k)];
      params[b][static_cast<size_t>(k)] = keep + h;
      cost.Evaluate(p.data(), rp.data(), nullptr);
      params[b][static_cast<size_t>(k)] = keep - h;
      cost.Evaluate(p.data(), rm.data(), nullptr);
      params[b][static_cast<size_t>(k)] = keep;
      for (int i = 0; i < m; ++i) {
        const double numeric = (rp[static_cast<size_t>(i)] - rm[static_cast<size_t>(i)]) / (2 * h);
        EXPECT_NEAR(J[b][static_cast<size_t>(i * sizes[b] + k)], numeric, tol * std::max(1.0, std::abs(numeric)))
            << "block " << b << " param " << k << " residual " << i;
      }
    }
}

Isometry3 some_pose() {
  return pose_from_xyz_rpy({0.3, -0.2, 0.5}, {0.4, -0.3, 1.1});
}
}  // namespace

TEST(CostFunctions, PoseParamsRoundTrip) {
  const Isometry3 T = some_pose();
  EXPECT_TRUE(params_to_pose(pose_to_params(T)).isApprox(T, 1e-12));
  EXPECT_TRUE(params_to_pose(pose_to_params(Isometry3::Identity())).isApprox(Isometry3::Identity()));
}

TEST(CostFunctions, ReprojectionZeroAtTruthAndJacobian) {
  const PinholeCamera K;
  const Isometry3 T = some_pose();
  const Eigen::Vector3d X_c(0.1, -0.05, 0.8);
  const Eigen::Vector3d X_w = T * X_c;
  const Eigen::Vector2d uv = *K.project(X_c);
  std::unique_ptr<ceres::CostFunction> c(ReprojectionCost::create(K, uv.x(), uv.y(), 1.5));
  const PoseParams p = pose_to_params(T);
  std::vector<double> pose(p.data(), p.data() + 6), X(X_w.data(), X_w.data() + 3);
  double r[2];
  const double* blocks[] = {pose.data(), X.data()};
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  X[0] += 0.01;  // away from the answer for the Jacobian test
  expect_jacobians_match(*c, {pose, X}, 1e-5);
}

TEST(CostFunctions, ReprojectionDepthResidualAndJacobian) {
  const PinholeCamera K;
  const Isometry3 T = some_pose();
  const Eigen::Vector3d X_c(-0.2, 0.1, 1.2);
  const Eigen::Vector2d uv = *K.project(X_c);
  // Depth measured 2 cm short: the third residual is (1.2 - 1.18) / sigma_z.
  std::unique_ptr<ceres::CostFunction> c(ReprojectionDepthCost::create(K, uv.x(), uv.y(), 1.18, 1.0, 0.01));
  const PoseParams p = pose_to_params(T);
  const Eigen::Vector3d X_w = T * X_c;
  std::vector<double> pose(p.data(), p.data() + 6), X(X_w.data(), X_w.data() + 3);
  double r[3];
  const double* blocks[] = {pose.data(), X.data()};
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_NEAR(r[2], 2.0, 1e-9);
  pose[4] += 0.02;
  expect_jacobians_match(*c, {pose, X}, 1e-5);
}

TEST(CostFunctions, PosePriorResidualAndJacobian) {
  const Isometry3 T_prior = some_pose();
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  cov.diagonal() << 1e-4, 1e-4, 1e-4, 1e-6, 1e-6, 1e-6;  // 0.01 rad, 1 mm
  std::unique_ptr<ceres::CostFunction> c(PosePriorCost::create(T_prior, cov));
  // 2 mm off along world x: r = [0 0 0 2 0 0].
  Isometry3 T = T_prior;
  T.translation().x() += 0.002;
  PoseParams p = pose_to_params(T);
  std::vector<double> pose(p.data(), p.data() + 6);
  double r[6];
  const double* blocks[] = {pose.data()};
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r[i], i == 3 ? 2.0 : 0.0, 1e-7) << i;
  // Rotated by 0.02 rad about the camera z: rotation residual 2 along z.
  T = T_prior;
  T.linear() = T_prior.rotation() * Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p = pose_to_params(T);
  pose.assign(p.data(), p.data() + 6);
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[2], 2.0, 1e-6);
  EXPECT_NEAR(r[0], 0.0, 1e-6);
  pose[0] += 0.05;
  pose[5] -= 0.01;
  expect_jacobians_match(*c, {pose}, 1e-5);
}

TEST(CostFunctions, PosePriorFromInformationMatchesTheCovarianceForm) {
  const Isometry3 T_prior = some_pose();
  Eigen::Matrix<double, 6, 6> cov = Eigen::Matrix<double, 6, 6>::Zero();
  cov.diagonal() << 1e-4, 4e-4, 1e-4, 1e-6, 2e-6, 1e-6;
  cov(3, 4) = cov(4, 3) = 5e-7;
  std::unique_ptr<ceres::CostFunction> a(PosePriorCost::create(T_prior, cov));
  std::unique_ptr<ceres::CostFunction> b(PosePriorCost::create_from_information(T_prior, cov.inverse()));
  Isometry3 T = T_prior;
  T.translation() += Eigen::Vector3d(0.002, -0.001, 0.003);
  T.linear() = T_prior.rotation() * Eigen::AngleAxisd(0.03, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const PoseParams p = pose_to_params(T);
  std::vector<double> pose(p.data(), p.data() + 6);
  const double* blocks[] = {pose.data()};
  double ra[6], rb[6];
  ASSERT_TRUE(a->Evaluate(blocks, ra, nullptr));
  ASSERT_TRUE(b->Evaluate(blocks, rb, nullptr));
  // Different square roots of the same information: the same squared norm.
  double na = 0, nb = 0;
  for (int i = 0; i < 6; ++i) {
    na += ra[i] * ra[i];
    nb += rb[i] * rb[i];
  }
  EXPECT_NEAR(na, nb, 1e-9 * na);
  expect_jacobians_match(*b, {pose}, 1e-5);
  // A singular information (translation along x unconstrained): no residual along it.
  Eigen::Matrix<double, 6, 6> info = cov.inverse();
  info.row(3).setZero();
  info.col(3).setZero();
  std::unique_ptr<ceres::CostFunction> c(PosePriorCost::create_from_information(T_prior, info));
  Isometry3 Tx = T_prior;
  Tx.translation().x() += 0.5;
  const PoseParams px = pose_to_params(Tx);
  std::vector<double> posex(px.data(), px.data() + 6);
  const double* bx[] = {posex.data()};
  double rc[6];
  ASSERT_TRUE(c->Evaluate(bx, rc, nullptr));
  for (double v : rc) EXPECT_NEAR(v, 0.0, 1e-6);
}

TEST(CostFunctions, RelativePoseResidualAndJacobian) {
  const Isometry3 T_a = some_pose();
  const Isometry3 T_ab = pose_from_xyz_rpy({0.05, -0.02, 0.01}, {0.02, 0.1, -0.05});
  const Isometry3 T_b = T_a * T_ab;
  Eigen::Matrix<double, 6, 6> info = Eigen::Matrix<double, 6, 6>::Zero();
  info.diagonal() << 1e4, 1e4, 1e4, 1e6, 1e6, 1e6;  // 0.01 rad, 1 mm
  std::unique_ptr<ceres::CostFunction> c(RelativePoseCost::create(T_ab, info));
  PoseParams pa = pose_to_params(T_a), pb = pose_to_params(T_b);
  std::vector<double> a(pa.data(), pa.data() + 6), b(pb.data(), pb.data() + 6);
  double r[6];
  const double* blocks[] = {a.data(), b.data()};
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-6);  // the measurement itself
  // b 2 mm further along a's x axis: translation residual 2 along x.
  const Isometry3 T_b2 = T_a * (Isometry3(Eigen::Translation3d(0.002, 0, 0)) * T_ab);
  pb = pose_to_params(T_b2);
  b.assign(pb.data(), pb.data() + 6);
  ASSERT_TRUE(c->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(r[3], 2.0, 1e-5);
  EXPECT_NEAR(r[4], 0.0, 1e-5);
  // Moving both by the same world motion changes nothing.
  const Isometry3 W = pose_from_xyz_rpy({1.0, 2.0, -0.5}, {0.5, 0.2, -1.0});
  const PoseParams wa = pose_to_params(W * T_a), wb = pose_to_params(W * T_b);
  std::vector<double> a2(wa.data(), wa.data() + 6), b2(wb.data(), wb.data() + 6);
  const double* blocks2[] = {a2.data(), b2.data()};
  ASSERT_TRUE(c->Evaluate(blocks2, r, nullptr));
  for (double v : r) EXPECT_NEAR(v, 0.0, 1e-5);
  a[1] += 0.03;
  b[4] -= 0.01;
  expect_jacobians_match(*c, {a, b}, 1e-5);
}
