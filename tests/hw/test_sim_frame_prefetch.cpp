// The simulated camera rendering ahead on a thread of its own: its frames are bit for bit
// those of SimCamera::capture(pose_i, i, i / fps) in order (noise and detections on), a
// camera that cannot be made throws from the constructor, a frame past the last pose is
// out of range, and one destroyed with frames still pending stops without a hang.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_frame_prefetch.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
using namespace activemap::hw::sim;

namespace {
Scene default_scene() { return load_scene_or_throw(activemap::testing::source_dir() / "assets/scenes/default.yaml"); }

std::vector<slam::Isometry3> arc(size_t n) {
  std::vector<slam::Isometry3> poses;
  for (size_t i = 0; i < n; ++i) {
    slam::Isometry3 T;
    const double a = 0.15 * static_cast<double>(i);
    EXPECT_TRUE(slam::camera_look_at({0.42 + 0.3 * std::cos(a), 0.3 * std::sin(a), 0.45}, {0.42, 0.0, 0.0}, &T));
    poses.push_back(T);
  }
  return poses;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && (a.empty() || cv::norm(a, b, cv::NORM_INF) == 0.0);
}
}  // namespace

TEST(SimFramePrefetch, FramesAreThoseOfCaptureInOrderBitForBit) {
  const Scene scene = default_scene();
  const auto poses = arc(5);
  const double fps = 30.0;
  SimCamera direct(scene);
  SimFramePrefetch ahead(scene, SimCameraOptions{}, poses, fps, 2);
  for (size_t i = 0; i < poses.size(); ++i) {
    const SimFrame want = direct.capture(poses[i], i, static_cast<double>(i) / fps);
    const SimFrame got = ahead.next();
    EXPECT_EQ(got.index, i);
    EXPECT_EQ(got.timestamp, want.timestamp);
    EXPECT_TRUE(got.T_world_camera.isApprox(want.T_world_camera, 0.0)) << i;
    EXPECT_TRUE(same(got.bgr, want.bgr)) << i;
    EXPECT_TRUE(same(got.depth, want.depth)) << i;
    EXPECT_TRUE(same(got.depth_clean, want.depth_clean)) << i;
    EXPECT_TRUE(same(got.ids, want.ids)) << i;
    ASSERT_EQ(got.detections.size(), want.detections.size()) << i;
    for (size_t k = 0; k < want.detections.size(); ++k) {
      EXPECT_EQ(got.detections[k].class_name, want.detections[k].class_name);
      EXPECT_EQ(got.detections[k].x1, want.detections[k].x1);
      EXPECT_EQ(got.detections[k].y2, want.detections[k].y2);
      EXPECT_EQ(got.detections[k].score, want.detections[k].score);
      EXPECT_TRUE(same(got.detections[k].mask, want.detections[k].mask)) << i << " " << k;
    }
  }
  EXPECT_THROW(ahead.next(), std::out_of_range);
}

TEST(SimFramePrefetch, ACameraThatCannotBeMadeThrowsFromTheConstructor) {
  Scene scene = default_scene();
  scene.objects.at(0).texture = "/nonexistent/texture.png";
  EXPECT_THROW(SimFramePrefetch(scene, SimCameraOptions{}, arc(3), 30.0), std::runtime_error);
}

TEST(SimFramePrefetch, DestroyedWithFramesPendingItStops) {
  const Scene scene = default_scene();
  SimFramePrefetch ahead(scene, SimCameraOptions{}, arc(20), 30.0, 3);
  const SimFrame first = ahead.next();
  EXPECT_EQ(first.index, 0u);
  EXPECT_FALSE(first.bgr.empty());
}  // the destructor stops the thread after at most the frame it is rendering
