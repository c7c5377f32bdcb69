#pragma once
// The one seam between Eigen (what render/'s public interfaces take: poses, model matrices,
// colours) and GLM (the GL-side maths inside render/: projection, view, model and normal
// matrices, the uniforms handed to glUniform*). Only render/ and its tests include this.
//
// Convention: both libraries store 4x4 matrices column-major. Eigen's M(row, col) is GLM's
// m[col][row]; glm::value_ptr(m) and Eigen's M.data() give the same 16 numbers in the same
// order (column 0 first), which is what glUniformMatrix4fv(..., GL_FALSE, ...) expects.
// The conversions copy element by element (no casts between float and double here: dmat4
// <-> Matrix4d / Isometry3d, mat4 <-> Matrix4f), so a round trip is exact.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace activemap::render {

template <typename Scalar>
glm::mat<4, 4, Scalar, glm::defaultp> to_glm(const Eigen::Matrix<Scalar, 4, 4>& M) {
  glm::mat<4, 4, Scalar, glm::defaultp> m(Scalar(0));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = M(r, c);
  return m;
}

// A rigid pose as its homogeneous 4x4 matrix (last row 0 0 0 1).
inline glm::dmat4 to_glm(const Eigen::Isometry3d& T) { return to_glm(Eigen::Matrix4d(T.matrix())); }

template <typename Scalar>
glm::vec<3, Scalar, glm::defaultp> to_glm(const Eigen::Matrix<Scalar, 3, 1>& v) {
  return {v.x(), v.y(), v.z()};
}

template <typename Scalar>
Eigen::Matrix<Scalar, 4, 4> to_eigen(const glm::mat<4, 4, Scalar, glm::defaultp>& m) {
  Eigen::Matrix<Scalar, 4, 4> M;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) M(r, c) = m[c][r];
  return M;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> to_eigen(const glm::mat<3, 3, Scalar, glm::defaultp>& m) {
  Eigen::Matrix<Scalar, 3, 3> M;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) M(r, c) = m[c][r];
  return M;
}

template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> to_eigen(const glm::vec<3, Scalar, glm::defaultp>& v) {
  return {v.x, v.y, v.z};
}

// The rigid pose of a homogeneous dmat4 (its last row is ignored: it must be 0 0 0 1).
inline Eigen::Isometry3d to_eigen_isometry(const glm::dmat4& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix().topRows<3>() = to_eigen(m).topRows<3>();
  return T;
}

}  // namespace activemap::render
