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

namespace {
// The inverse rotation of T as a quaternion (w x y z) and T's translation.
void inverse_rotation_and_translation(const Isometry3& T, double q_inv[4], double t[3]) {
  const Eigen::Quaterniond q(T.rotation());
  q_inv[0] = q.w();
  q_inv[1] = -q.x();
  q_inv[2] = -q.y();
  q_inv[3] = -q.z();
  for (int k = 0; k < 3; ++k) t[k] = T.translation()[k];
}
}  // namespace

void PosePriorCost::set_prior(const Isometry3& T_prior) { inverse_rotation_and_translation(T_prior, q_prior_inv, t_prior); }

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
  inverse_rotation_and_translation(T_a_b_measured, q_measured_inv, t_measured);
  L = information_sqrt(information);
}

}  // namespace activemap::slam::tracking
