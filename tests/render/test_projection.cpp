#include <gtest/gtest.h>

#include "activemap/render/projection.hpp"

using namespace activemap;

TEST(Projection, GlMatricesReproduceThePinholeProjection) {
  slam::PinholeCamera K;
  K.width = 640;
  K.height = 480;
  K.fx = 520.0;
  K.fy = 515.0;
  K.cx = 322.3;
  K.cy = 236.1;
  slam::Isometry3 T_w_c;
  ASSERT_TRUE(slam::camera_look_at({0.2, 0.1, 0.5}, {0.45, -0.05, 0.0}, &T_w_c));
  const Eigen::Matrix4f P = render::gl_projection(K, 0.05, 4.0);
  const Eigen::Matrix4f V = render::gl_view(T_w_c);
  for (const Eigen::Vector3d& p_w : {Eigen::Vector3d(0.45, -0.05, 0.0), Eigen::Vector3d(0.3, 0.2, 0.1),
                                    Eigen::Vector3d(0.6, -0.3, 0.02)}) {
    const Eigen::Vector3d p_c = T_w_c.inverse() * p_w;
    const auto uv = K.project(p_c);
    ASSERT_TRUE(uv);
    const Eigen::Vector4f clip = P * V * Eigen::Vector4f(p_w.x(), p_w.y(), p_w.z(), 1.0f);
    const Eigen::Vector3f ndc = clip.head<3>() / clip.w();
    // Window coordinates; GL rows count from the bottom, image rows from the top.
    const double x_win = (ndc.x() + 1.0) * 0.5 * K.width;
    const double y_win = (ndc.y() + 1.0) * 0.5 * K.height;
    EXPECT_NEAR(x_win - 0.5, uv->x(), 1e-3);
    EXPECT_NEAR(K.height - y_win - 0.5, uv->y(), 1e-3);
    EXPECT_NEAR(clip.w(), p_c.z(), 1e-5);  // w = camera depth
    EXPECT_GT(ndc.z(), -1.0f);
    EXPECT_LT(ndc.z(), 1.0f);
  }
}
