#include "activemap/render/projection.hpp"

namespace activemap::render {

Eigen::Matrix4f gl_projection(const slam::PinholeCamera& K, double n, double f) {
  // Derivation: x_e = x_c, y_e = -y_c, z_e = -z_c, w_clip = -z_e. Window x = u + 0.5 and
  // window y (from the bottom) = H - (v + 0.5).
  const double W = K.width, H = K.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * K.fx / W;
  P(0, 2) = 1.0 - 2.0 * (K.cx + 0.5) / W;
  P(1, 1) = 2.0 * K.fy / H;
  P(1, 2) = 2.0 * (K.cy + 0.5) / H - 1.0;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return P.cast<float>();
}

Eigen::Matrix4f gl_view(const slam::Isometry3& T_world_camera) {
  Eigen::Matrix4d cv_to_gl = Eigen::Matrix4d::Identity();
  cv_to_gl(1, 1) = -1.0;
  cv_to_gl(2, 2) = -1.0;
  return (cv_to_gl * T_world_camera.inverse().matrix()).cast<float>();
}

}  // namespace activemap::render
