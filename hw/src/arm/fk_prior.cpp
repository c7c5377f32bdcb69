#include "activemap/hw/arm/fk_prior.hpp"

#include <algorithm>

#include "activemap/hw/arm.hpp"

namespace activemap::hw {

namespace arm {
namespace {
// e = [Log(R0^T R); t - t0] of T against T0.
Eigen::Matrix<double, 6, 1> pose_error(const slam::Isometry3& T0, const slam::Isometry3& T) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd aa(T0.rotation().transpose() * T.rotation());
  e.head<3>() = aa.angle() * aa.axis();
  e.tail<3>() = T.translation() - T0.translation();
  return e;
}
}  // namespace

Eigen::Matrix<double, 6, 6> fk_prior_covariance(const ArmModel& model, const JointVector& q, double sigma_rad) {
  const slam::Isometry3 T0 = model.T_world_camera(q);
  Eigen::MatrixXd J(6, q.size());
  constexpr double h = 1e-6;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    J.col(j) = (pose_error(T0, model.T_world_camera(qp)) - pose_error(T0, model.T_world_camera(qm))) / (2 * h);
  }
  Eigen::Matrix<double, 6, 6> C = sigma_rad * sigma_rad * J * J.transpose();
  // Floor: a 6-DoF arm has a full-rank Jacobian away from singularities; keep C invertible.
  C.diagonal().head<3>().array() += 1e-10;
  C.diagonal().tail<3>().array() += 1e-10;
  return C;
}
}  // namespace arm

slam::OdometryPrior arm_prior(const Arm& arm, const ArmSample& sample) {
  slam::OdometryPrior prior;
  prior.T_world_camera = sample.T_world_camera;
  prior.covariance = arm::fk_prior_covariance(arm.model(), sample.q, std::max(arm.joint_sigma_rad(), 1e-6));
  return prior;
}

}  // namespace activemap::hw
