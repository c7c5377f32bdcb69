// The EGL renderer against analytic truth (Mesa llvmpipe, no display).
#include <gtest/gtest.h>

#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/render/render_error.hpp"

using namespace activemap;

namespace {
slam::PinholeCamera kinect() {
  slam::PinholeCamera K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 525.0;
  K.cx = 319.5;
  K.cy = 239.5;
  return K;
}

Eigen::Matrix4f translation(double x, double y, double z) {
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.block<3, 1>(0, 3) = Eigen::Vector3f(x, y, z);
  return T;
}
}  // namespace

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    r = std::make_unique<render::OffscreenRenderer>();
    const int plane = r->add_mesh(render::make_cuboid({0.5, 0.5, 0.01}, 0.0));
    const int cube = r->add_mesh(render::make_cuboid({0.04, 0.04, 0.04}, 0.0));
    // Desk slab with its top at z = 0; a cube standing on it at (0.4, 0.05).
    render::RenderItem desk{plane, -1, {0.6f, 0.5f, 0.4f}, translation(0.4, 0, -0.01), 7, 0.1f};
    render::RenderItem box{cube, -1, {0.2f, 0.4f, 0.9f}, translation(0.4, 0.05, 0.04), 3, 0.1f};
    r->set_items({desk, box});
    r->set_lights({{{0.2f, 0.1f, -1.0f}, {1, 1, 1}, 0.7f}}, 0.3f);
  }
  std::unique_ptr<render::OffscreenRenderer> r;
};

TEST_F(RendererTest, ReportsLlvmpipeOrAnotherRenderer) { EXPECT_FALSE(r->renderer_name().empty()); }

TEST_F(RendererTest, DepthUnderTheCubeTopCentreIsTheCameraToFaceDistance) {
  render::RenderCamera cam;
  cam.K = kinect();
  // Tilted view so that the test is not only about a fronto-parallel plane.
  ASSERT_TRUE(slam::camera_look_at({0.15, -0.2, 0.55}, {0.4, 0.05, 0.08}, &cam.T_world_camera));
  const render::RenderFrame f = r->render(cam);
  ASSERT_EQ(f.depth.type(), CV_32FC1);
  const Eigen::Vector3d top_centre_w(0.4, 0.05, 0.08);
  const Eigen::Vector3d p_c = cam.T_world_camera.inverse() * top_centre_w;
  const auto uv = cam.K.project(p_c);
  ASSERT_TRUE(uv && cam.K.inside(*uv));
  // Analytic depth of the top face (plane z = 0.08) along the ray of the nearest pixel.
  const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
  const Eigen::Vector3d ray_c = cam.K.backproject(u, v, 1.0);
  const Eigen::Vector3d ray_w = cam.T_world_camera.linear() * ray_c;
  const Eigen::Vector3d eye = cam.T_world_camera.translation();
  const double s = (0.08 - eye.z()) / ray_w.z();  // camera z of the hit, since ray_c.z = 1
  EXPECT_NEAR(f.depth.at<float>(v, u), s, 1e-3);
  EXPECT_NEAR(f.depth.at<float>(v, u), p_c.z(), 3e-3);  // and close to the centre's own depth
  EXPECT_EQ(f.ids.at<uint16_t>(v, u), 3);
}

TEST_F(RendererTest, DeskDepthMatchesThePlaneEverywhere) {
  render::RenderCamera cam;
  cam.K = kinect();
  ASSERT_TRUE(slam::camera_look_at({0.4, -0.3, 0.5}, {0.4, 0.1, 0.0}, &cam.T_world_camera));
  const render::RenderFrame f = r->render(cam);
  const Eigen::Vector3d eye = cam.T_world_camera.translation();
  int checked = 0;
  for (int v = 0; v < 480; v += 37) {
    for (int u = 0; u < 640; u += 41) {
      if (f.ids.at<uint16_t>(v, u) != 7) continue;
      const Eigen::Vector3d ray_w = cam.T_world_camera.linear() * cam.K.backproject(u, v, 1.0);
      const double z = -eye.z() / ray_w.z();
      EXPECT_NEAR(f.depth.at<float>(v, u), z, 1e-3) << u << "," << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST_F(RendererTest, NothingHitGivesZeroDepthAndIdAndBackground) {
  render::RenderCamera cam;
  cam.K = kinect();
  ASSERT_TRUE(slam::camera_look_at({0.4, 0, 0.5}, {0.4, 0, 1.5}, &cam.T_world_camera));  // up
  r->set_background({0.0f, 1.0f, 0.0f});
  const render::RenderFrame f = r->render(cam);
  EXPECT_EQ(cv::countNonZero(f.depth), 0);
  EXPECT_EQ(cv::countNonZero(f.ids), 0);
  EXPECT_EQ(f.bgr.at<cv::Vec3b>(240, 320), cv::Vec3b(0, 255, 0));
}

TEST_F(RendererTest, ImageSizeFollowsTheIntrinsics) {
  render::RenderCamera cam;
  cam.K = kinect();
  cam.K.width = 320;
  cam.K.height = 200;
  cam.K.cx = 159.5;
  cam.K.cy = 99.5;
  ASSERT_TRUE(slam::camera_look_at({0.4, 0, 0.5}, {0.4, 0, 0}, &cam.T_world_camera));
  const render::RenderFrame f = r->render(cam);
  EXPECT_EQ(f.bgr.cols, 320);
  EXPECT_EQ(f.depth.rows, 200);
  EXPECT_EQ(f.ids.at<uint16_t>(100, 160), 7);  // the optical axis meets the desk at (0.4, 0)
}

TEST(Renderer, BadInputsAreClearErrors) {
  render::OffscreenRenderer r;
  EXPECT_THROW(r.add_mesh(render::MeshData{}), render::RenderError);
  EXPECT_THROW(r.add_texture(cv::Mat()), render::RenderError);
  render::RenderItem bad;
  bad.mesh = 42;
  EXPECT_THROW(r.set_items({bad}), render::RenderError);
  render::RenderCamera cam;
  cam.near_m = 0.0;
  EXPECT_THROW(r.render(cam), render::RenderError);
}
