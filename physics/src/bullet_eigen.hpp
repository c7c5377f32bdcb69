#pragma once
// Conversions between Eigen (the project's types) and Bullet (double-precision build:
// btScalar is double, see physics/CMakeLists.txt).
#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>

namespace activemap::physics {

static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be the double-precision build");

inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, to_bt(T.translation()));
}

inline Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const btMatrix3x3& b = t.getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = b[r][c];
  T.translation() = to_eigen(t.getOrigin());
  return T;
}

}  // namespace activemap::physics
