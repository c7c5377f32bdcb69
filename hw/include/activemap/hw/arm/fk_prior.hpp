#pragma once
// The covariance of the camera pose FK(q) when the joint readings have independent
// Gaussian noise: J S_q J^T, J by central differences of the pose error over the joints.
#include <Eigen/Core>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm {

// 6x6, rotation (rad, camera frame) then translation (m, world), see slam::OdometryPrior;
// sigma_rad per joint. A 1e-10 floor on the diagonal keeps it invertible.
Eigen::Matrix<double, 6, 6> fk_prior_covariance(const ArmModel& model, const JointVector& q, double sigma_rad);

}  // namespace activemap::hw::arm
