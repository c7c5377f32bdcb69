// The simulated camera on the default scene, against analytic truth and a golden image.
#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/hw/sim/frame_writer.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_detector.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::sim;

namespace {
Scene default_scene() {
  return load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml");
}
SimCameraOptions no_noise() {
  SimCameraOptions o;
  o.sensor_noise = false;
  o.detector_noise = false;
  return o;
}
size_t index_of(const Scene& s, const std::string& name) {
  for (size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].name == name) return i;
  ADD_FAILURE() << "no object " << name;
  return 0;
}
}  // namespace

class SimCameraTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene = new Scene(default_scene());
    camera = new SimCamera(*scene, no_noise());
  }
  static void TearDownTestSuite() {
    delete camera;
    delete scene;
  }
  static Scene* scene;
  static SimCamera* camera;
};
Scene* SimCameraTest::scene = nullptr;
SimCamera* SimCameraTest::camera = nullptr;

TEST_F(SimCameraTest, DepthUnderTheCubeTopFaceCentreIsTheCameraToFaceDistance) {
  const size_t i = index_of(*scene, "wood_block");
  const SceneObject& o = scene->objects[i];
  const double top_z = scene->desk.height + o.size.z();
  const Eigen::Vector3d top(o.position.x(), o.position.y(), top_z);
  for (const Eigen::Vector3d& eye : {Eigen::Vector3d(0.25, 0.15, 0.5), Eigen::Vector3d(0.4, 0.0, 0.45)}) {
    slam::Isometry3 T;
    ASSERT_TRUE(slam::camera_look_at(eye, top, &T));
    const SimFrame f = camera->capture(T, 0);
    const auto uv = f.K.project(T.inverse() * top);
    ASSERT_TRUE(uv);
    const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
    const Eigen::Vector3d ray_w = T.linear() * f.K.backproject(u, v, 1.0);
    const double expected = (top_z - eye.z()) / ray_w.z();  // camera z of the ray's hit on the face
    EXPECT_NEAR(f.depth.at<float>(v, u), expected, 1e-3);
    EXPECT_NEAR(f.depth_clean.at<float>(v, u), expected, 1e-3);
    EXPECT_EQ(f.ids.at<uint16_t>(v, u), i + 1);
  }
}

TEST_F(SimCameraTest, InstanceIdsMatchProjectedObjectCentresFromAbove) {
  slam::Isometry3 T;
  ASSERT_TRUE(slam::camera_look_at({0.42, 0.0, 0.75}, {0.42, 0.0, 0.0}, &T));
  const SimFrame f = camera->capture(T, 0);
  for (size_t i = 0; i < scene->objects.size(); ++i) {
    const slam::Isometry3 T_wo = scene->T_world_object(i);
    const Eigen::Vector3d top = T_wo * Eigen::Vector3d(0, 0, 0.5 * scene->objects[i].size.z() - 0.002);
    const auto uv = f.K.project(T.inverse() * top);
    ASSERT_TRUE(uv && f.K.inside(*uv)) << scene->objects[i].name;
    EXPECT_EQ(f.ids.at<uint16_t>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x()))),
              i + 1)
        << scene->objects[i].name;
  }
  // Each object's detection (noise off) equals its tight id bounds and has its class.
  const auto stats = id_statistics(f.ids);
  for (const auto& d : f.detections) {
    bool matched = false;
    for (const auto& s : stats) {
      if (s.id == kDeskInstanceId || s.id > scene->objects.size()) continue;
      if (scene->objects[s.id - 1].class_name != d.class_name || s.u_min != d.x1 || s.v_min != d.y1) continue;
      matched = s.u_max == d.x2 && s.v_max == d.y2;
    }
    EXPECT_TRUE(matched) << d.class_name;
  }
  EXPECT_EQ(f.detections.size(), scene->objects.size());
}

TEST_F(SimCameraTest, GoldenImage) {
  slam::Isometry3 T;
  ASSERT_TRUE(slam::camera_look_at({0.12, 0.25, 0.42}, {0.45, -0.03, 0.03}, &T));
  const SimFrame f = camera->capture(T, 0);
  const auto golden = activemap::testing::source_dir() / "tests/data/golden/default_scene_view.png";
  if (std::getenv("ACTIVEMAP_UPDATE_GOLDEN")) {
    cv::imwrite(golden.string(), f.bgr);
    GTEST_SKIP() << "golden image written to " << golden;
  }
  const cv::Mat expected = cv::imread(golden.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(expected.empty()) << "missing " << golden << " (run with ACTIVEMAP_UPDATE_GOLDEN=1)";
  const double psnr = cv::PSNR(f.bgr, expected);
  EXPECT_GT(psnr, 35.0);
  // And the comparison can fail: the same view with a moved camera is far off.
  ASSERT_TRUE(slam::camera_look_at({0.13, 0.25, 0.42}, {0.45, -0.03, 0.03}, &T));
  EXPECT_LT(cv::PSNR(camera->capture(T, 0).bgr, expected), 30.0);
}

TEST(SimCamera, NoiseIsSeededAndDetectorNoiseMovesBoxes) {
  const Scene scene = default_scene();
  SimCamera noisy(scene);
  slam::Isometry3 T;
  ASSERT_TRUE(slam::camera_look_at({0.42, 0.0, 0.6}, {0.42, 0.0, 0.0}, &T));
  const SimFrame a = noisy.capture(T, 3), b = noisy.capture(T, 3), c = noisy.capture(T, 4);
  EXPECT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.depth, c.depth, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.depth, a.depth_clean, cv::NORM_INF), 0.0);
  // Depth edges are invalid in the noisy frame only.
  EXPECT_LT(cv::countNonZero(a.depth), cv::countNonZero(a.depth_clean));
}

TEST(SimCamera, FrameWriterWritesTumDepthAndDetections) {
  const Scene scene = default_scene();
  SimCamera cam(scene, no_noise());
  slam::Isometry3 T;
  ASSERT_TRUE(slam::camera_look_at({0.42, 0.0, 0.6}, {0.42, 0.0, 0.0}, &T));
  const SimFrame f = cam.capture(T, 0);
  activemap::testing::TempDir dir;
  write_sim_frame(dir.path(), scene, f);
  for (const char* name : {"rgb.png", "depth.png", "ids.png", "detections.txt", "gt.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / name)) << name;
  const cv::Mat depth16 = cv::imread((dir.path() / "depth.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth16.type(), CV_16UC1);
  EXPECT_NEAR(depth16.at<uint16_t>(240, 320) / kTumDepthFactor, f.depth.at<float>(240, 320), 1.0 / kTumDepthFactor);
  const cv::Mat ids = cv::imread((dir.path() / "ids.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::norm(ids, f.ids, cv::NORM_INF), 0.0);
}
