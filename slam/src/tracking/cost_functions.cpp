#include "activemap/slam/tracking/cost_functions.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace activemap::slam::tracking {

PoseParams pose_to_params(const Isometry3& T) {
  const Eigen::AngleAxisd aa(T.rotation());
  PoseParams p;
  p.head<3>() = aa.angle() * aa.axis();
  p.tail<3>() = T.translation();
  return p;
}

Isometry3 params_to_pose(const PoseParams& p) {
  Isometry3 T = Isometry3::Identity();
  const double angle = p.head<3>().norm();
  if (angle > 1e-12) T.linear() = Eigen::AngleAxisd(angle, p.head<3>() / angle).toRotationMatrix();
  T.translation() = p.tail<3>();
  return T;
}

void PosePriorCost::set_prior(const Isometry3& T_prior) {
  const Eigen::Quaterniond q(T_prior.rotation());
  q_prior_inv[0] = q.w();
  q_prior_inv[1] = -q.x();
  q_prior_inv[2] = -q.y();
  q_prior_inv[3] = -q.z();
  for (int k = 0; k < 3; ++k) t_prior[k] = T_prior.translation()[k];
}

PosePriorCost::PosePriorCost(const Isometry3& T_prior, const Eigen::Matrix<double, 6, 6>& covariance) {
  set_prior(T_prior);
  // L = chol(covariance^-1)^T so that |L e|^2 = e^T covariance^-1 e.
  const Eigen::Matrix<double, 6, 6> info = covariance.inverse();
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(0.5 * (info + info.transpose()));
  L = llt.matrixU();
}

ceres::CostFunction* PosePriorCost::create_from_information(const Isometry3& T_prior,
                                                            const Eigen::Matrix<double, 6, 6>& information) {
  auto* c = new PosePriorCost();
  c->set_prior(T_prior);
  c->L = information_sqrt(information);
  return new ceres::AutoDiffCostFunction<PosePriorCost, 6, 6>(c);
}

Eigen::Matrix<double, 6, 6> information_sqrt(const Eigen::Matrix<double, 6, 6>& information) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(0.5 * (information + information.transpose()));
  const Eigen::Matrix<double, 6, 1> s = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return s.asDiagonal() * eig.eigenvectors().transpose();
}

RelativePoseCost::RelativePoseCost(const Isometry3& T_a_b_measured, const Eigen::Matrix<double, 6, 6>& information) {
  const Eigen::Quaterniond q(T_a_b_measured.rotation());
  q_measured_inv[0] = q.w();
  q_measured_inv[1] = -q.x();
  q_measured_inv[2] = -q.y();
  q_measured_inv[3] = -q.z();
  for (int k = 0; k < 3; ++k) t_measured[k] = T_a_b_measured.translation()[k];
  L = information_sqrt(information);
}

}  // namespace activemap::slam::tracking
