#include "activemap/render/projection.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "activemap/render/glm_eigen.hpp"

namespace activemap::render {

glm::dmat4 gl_clip_from_eye(const slam::PinholeCamera& K, double n, double f) {
  // Derivation: x_e = x_c, y_e = -y_c, z_e = -z_c, w_clip = -z_e. Window x = u + 0.5 and
  // window y (from the bottom) = H - (v + 0.5). GLM indexes P[column][row].
  const double W = K.width, H = K.height;
  glm::dmat4 P(0.0);
  P[0][0] = 2.0 * K.fx / W;
  P[2][0] = 1.0 - 2.0 * (K.cx + 0.5) / W;
  P[1][1] = 2.0 * K.fy / H;
  P[2][1] = 2.0 * (K.cy + 0.5) / H - 1.0;
  P[2][2] = -(f + n) / (f - n);
  P[3][2] = -2.0 * f * n / (f - n);
  P[2][3] = -1.0;
  return P;
}

glm::dmat4 gl_eye_from_world(const slam::Isometry3& T_world_camera) {
  // T_camera_world = [R^T, -R^T t] (rigid inverse), then OpenCV camera -> GL eye axes.
  const glm::dmat4 T_wc = to_glm(T_world_camera);
  const glm::dmat3 R_cw = glm::transpose(glm::dmat3(T_wc));
  const glm::dvec3 t_cw = -(R_cw * glm::dvec3(T_wc[3]));
  glm::dmat4 T_cw(R_cw);
  T_cw[3] = glm::dvec4(t_cw, 1.0);
  const glm::dmat4 cv_to_gl = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, -1.0));
  return cv_to_gl * T_cw;
}

Eigen::Matrix4f gl_projection(const slam::PinholeCamera& K, double n, double f) {
  return to_eigen(glm::mat4(gl_clip_from_eye(K, n, f)));
}

Eigen::Matrix4f gl_view(const slam::Isometry3& T_world_camera) {
  return to_eigen(glm::mat4(gl_eye_from_world(T_world_camera)));
}

}  // namespace activemap::render
