// The GLM-built GL matrices against the pinhole formula and the previous Eigen-built view
// matrix, and the Eigen <-> GLM seam (glm_eigen.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "activemap/render/glm_eigen.hpp"
#include "activemap/render/projection.hpp"

using namespace activemap;

namespace {

slam::PinholeCamera camera(int w, int h, double fx, double fy, double cx, double cy) {
  slam::PinholeCamera K;
  K.width = w;
  K.height = h;
  K.fx = fx;
  K.fy = fy;
  K.cx = cx;
  K.cy = cy;
  return K;
}

// The OpenGL clip-from-eye matrix of an OpenCV pinhole camera, rows as written on paper:
// window x = u + 0.5, window y (from the bottom) = H - (v + 0.5), w_clip = z_camera.
Eigen::Matrix4d expected_projection(const slam::PinholeCamera& K, double n, double f) {
  const double W = K.width, H = K.height;
  Eigen::Matrix4d P;
  P << 2.0 * K.fx / W, 0.0, 1.0 - 2.0 * (K.cx + 0.5) / W, 0.0,  //
      0.0, 2.0 * K.fy / H, 2.0 * (K.cy + 0.5) / H - 1.0, 0.0,   //
      0.0, 0.0, -(f + n) / (f - n), -2.0 * f * n / (f - n),     //
      0.0, 0.0, -1.0, 0.0;
  return P;
}

// The view matrix as render/ built it with Eigen before GLM: OpenCV axes -> GL eye axes
// (y and z negated) after the camera-from-world pose.
Eigen::Matrix4d previous_eigen_view(const slam::Isometry3& T_world_camera) {
  Eigen::Matrix4d cv_to_gl = Eigen::Matrix4d::Identity();
  cv_to_gl(1, 1) = -1.0;
  cv_to_gl(2, 2) = -1.0;
  return cv_to_gl * T_world_camera.inverse().matrix();
}

slam::Isometry3 some_pose(double ex, double ey, double ez, double tx, double ty, double tz) {
  slam::Isometry3 T;
  EXPECT_TRUE(slam::camera_look_at({ex, ey, ez}, {tx, ty, tz}, &T));
  return T;
}

}  // namespace

TEST(GlmProjection, EqualsThePinholeFormulaElementByElement) {
  struct Case {
    slam::PinholeCamera K;
    double near_m, far_m;
  };
  const Case cases[] = {
      {camera(640, 480, 520.0, 515.0, 322.3, 236.1), 0.05, 4.0},
      {camera(640, 480, 525.0, 525.0, 319.5, 239.5), 0.1, 10.0},
      {camera(320, 240, 262.5, 250.0, 160.2, 118.7), 0.01, 2.5},
      {camera(1280, 720, 910.0, 905.5, 641.0, 361.2), 0.2, 30.0},
  };
  for (const Case& c : cases) {
    const glm::dmat4 P = render::gl_clip_from_eye(c.K, c.near_m, c.far_m);
    const Eigen::Matrix4d E = expected_projection(c.K, c.near_m, c.far_m);
    const Eigen::Matrix4f P_float = render::gl_projection(c.K, c.near_m, c.far_m);
    for (int r = 0; r < 4; ++r)
      for (int col = 0; col < 4; ++col) {
        EXPECT_DOUBLE_EQ(P[col][r], E(r, col))
            << "row " << r << " col " << col;  // GLM: [column][row]
        EXPECT_EQ(P_float(r, col), static_cast<float>(E(r, col))) << "row " << r << " col " << col;
      }
  }
}

TEST(GlmProjection, ViewEqualsThePreviousEigenViewElementByElement) {
  for (const slam::Isometry3& T_w_c :
       {some_pose(0.2, 0.1, 0.5, 0.45, -0.05, 0.0), some_pose(-0.3, 0.4, 0.8, 0.1, 0.0, 0.02),
        some_pose(1.2, -0.7, 0.35, 0.0, 0.1, 0.0),
        slam::Isometry3(Eigen::Translation3d(0.1, -0.2, 0.3))}) {
    const glm::dmat4 V = render::gl_eye_from_world(T_w_c);
    const Eigen::Matrix4d E = previous_eigen_view(T_w_c);
    const Eigen::Matrix4f V_float = render::gl_view(T_w_c);
    for (int r = 0; r < 4; ++r)
      for (int col = 0; col < 4; ++col) {
        EXPECT_DOUBLE_EQ(V[col][r], E(r, col)) << "row " << r << " col " << col;
        EXPECT_EQ(V_float(r, col), static_cast<float>(E(r, col))) << "row " << r << " col " << col;
      }
    // The camera centre maps to the GL eye origin, a point ahead of the camera to negative z.
    const glm::dvec4 centre =
        V * glm::dvec4(render::to_glm(Eigen::Vector3d(T_w_c.translation())), 1.0);
    EXPECT_NEAR(glm::length(glm::dvec3(centre)), 0.0, 1e-12);
    const Eigen::Vector3d ahead_w = T_w_c * Eigen::Vector3d(0.0, 0.0, 1.0);
    const glm::dvec4 ahead_e = V * glm::dvec4(render::to_glm(ahead_w), 1.0);
    EXPECT_NEAR(ahead_e.z, -1.0, 1e-12);
  }
}

TEST(GlmEigen, PoseRoundTripsAndIsColumnMajor) {
  const slam::Isometry3 T = some_pose(-0.3, 0.4, 0.8, 0.1, 0.0, 0.02);
  const glm::dmat4 m = render::to_glm(T);
  // Column-major on both sides: the translation is GLM's column 3, and the 16 numbers of
  // glm::value_ptr are Eigen's data() in the same order.
  EXPECT_EQ(m[3][0], T.translation().x());
  EXPECT_EQ(m[3][1], T.translation().y());
  EXPECT_EQ(m[3][2], T.translation().z());
  EXPECT_EQ(m[0][1], T.linear()(1, 0));
  EXPECT_EQ(m[1][0], T.linear()(0, 1));
  EXPECT_EQ(m[3][3], 1.0);
  const Eigen::Matrix4d M = T.matrix();
  for (int i = 0; i < 16; ++i) EXPECT_EQ(glm::value_ptr(m)[i], M.data()[i]) << i;

  const slam::Isometry3 back = render::to_eigen_isometry(m);
  EXPECT_TRUE(back.matrix() == T.matrix());  // exact: element copies only
  EXPECT_TRUE(render::to_eigen(m) == M);

  Eigen::Matrix4f S = Eigen::Matrix4f::Identity();
  S.topLeftCorner<3, 3>() =
      (Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized()).toRotationMatrix() *
       Eigen::Vector3f(0.5f, 1.5f, 2.0f).asDiagonal());
  S.block<3, 1>(0, 3) = Eigen::Vector3f(0.1f, -0.2f, 0.3f);
  EXPECT_TRUE(render::to_eigen(render::to_glm(S)) == S);

  const Eigen::Vector3d v(0.25, -1.5, 3.0);
  const glm::dvec3 g = render::to_glm(v);
  EXPECT_EQ(g.x, 0.25);
  EXPECT_EQ(g.y, -1.5);
  EXPECT_EQ(g.z, 3.0);
  EXPECT_TRUE(render::to_eigen(g) == v);
}

// The normal matrix as gl_scene_uniforms.cpp builds it, against Eigen's (the previous one).
TEST(GlmEigen, NormalMatrixMatchesEigensInverseTranspose) {
  Eigen::Matrix4f S = Eigen::Matrix4f::Identity();
  S.topLeftCorner<3, 3>() =
      (Eigen::AngleAxisf(1.1f, Eigen::Vector3f(-1, 0.5f, 2).normalized()).toRotationMatrix() *
       Eigen::Vector3f(0.04f, 0.12f, 0.3f).asDiagonal());
  const Eigen::Matrix3f expected = S.topLeftCorner<3, 3>().inverse().transpose();
  const Eigen::Matrix3f got =
      render::to_eigen(glm::transpose(glm::inverse(glm::mat3(render::to_glm(S)))));
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-5f * expected.cwiseAbs().maxCoeff());
}
