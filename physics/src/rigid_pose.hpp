#pragma once
// Whether a transform is a finite rigid motion (rotation orthonormal, det +1).
#include <Eigen/Geometry>

namespace activemap::physics {

inline bool is_rigid_pose(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

}  // namespace activemap::physics
