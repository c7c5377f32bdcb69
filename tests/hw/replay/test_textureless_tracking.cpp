// Tracking where colour cannot: the default desk with every texture off (uniform colours),
// rendered by the simulator with its sensor noise along half an orbit of radius 0.6 m,
// tracked without the arm prior. The dense depth alignment holds the pose: every frame tracked,
// ATE <= 5 mm; five times sparser frames (10.5 cm and 10 deg apart): tracked, ATE <= 1 cm. With
// the depth alignment off, the same frames are lost or drift (the test that it matters).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "activemap/hw/sim/camera_path.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/tracking/tracker.hpp"

using namespace activemap;

namespace {
hw::sim::Scene textureless_desk() {
  auto scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/default.yaml");
  scene.desk.texture.clear();
  for (auto& o : scene.objects) o.texture.clear();
  return scene;
}

struct OrbitRun {
  int frames = 0, lost = 0, depth_held = 0;
  double ate_m = 0.0;
};

// Half of an orbit of radius 0.6 m (180 frames around: 2.1 cm and 2 deg apart), every
// `step`-th frame of its first 90.
OrbitRun track_orbit(const hw::sim::Scene& scene, int step, bool depth) {
  const auto full = hw::sim::camera_path(scene, "orbit", {.frames = 180, .orbit_radius_m = 0.6});
  EXPECT_TRUE(full);
  std::optional<std::vector<slam::Isometry3>> path(std::in_place);
  for (size_t i = 0; i < 90; i += static_cast<size_t>(step)) path->push_back((*full)[i]);
  const int frames = static_cast<int>(path->size());
  hw::sim::SimCamera camera(scene);
  slam::tracking::TrackerOptions o;
  o.use_prior = false;
  o.depth.enabled = depth;
  slam::tracking::Tracker tracker(o);
  std::vector<slam::eval::StampedPose> truth;
  OrbitRun run;
  for (int i = 0; i < frames; ++i) {
    const double t = i * step / 30.0;
    const hw::sim::SimFrame s = camera.capture((*path)[static_cast<size_t>(i)], static_cast<uint64_t>(i), t);
    slam::RgbdFrame f;
    f.timestamp = t;
    f.index = static_cast<uint64_t>(i);
    f.bgr = s.bgr;
    f.depth = s.depth;
    f.K = s.K;
    const auto r = tracker.track(f);
    if (r.state == slam::tracking::TrackingState::kLost || r.state == slam::tracking::TrackingState::kSkipped)
      ++run.lost;
    if (r.depth_tracked) ++run.depth_held;
    if (std::getenv("ACTIVEMAP_TEST_VERBOSE")) {
      const slam::Isometry3 T = (*path)[0] * r.T_world_camera;  // the first frame is the world
      std::printf("%3d %-12s feat %4d inl %4d depth %5d err %.1f mm %s\n", i, slam::tracking::state_name(r.state),
                  r.features, r.inliers, r.depth_pairs,
                  1000 * (T.translation() - (*path)[static_cast<size_t>(i)].translation()).norm(), r.note.c_str());
    }
    truth.push_back({t, (*path)[static_cast<size_t>(i)]});
    ++run.frames;
  }
  const auto poses = tracker.final_poses();
  std::vector<slam::eval::StampedPose> est;
  for (size_t i = 0; i < poses.size(); ++i) est.push_back({tracker.records()[i].timestamp, poses[i]});
  run.ate_m = slam::eval::trajectory_errors(slam::eval::associate(est, truth)).ate_rmse_m;
  return run;
}
}  // namespace

TEST(TexturelessTracking, DepthHoldsEveryFrameOfTheOrbit) {
  const auto scene = textureless_desk();
  const OrbitRun run = track_orbit(scene, 1, true);  // 2.1 cm, 2 deg apart
  EXPECT_EQ(run.lost, 0);
  EXPECT_GT(run.depth_held, 0);
  EXPECT_LE(run.ate_m, 0.005) << "ATE " << run.ate_m * 1000 << " mm, " << run.depth_held << " frames held by depth";
  RecordProperty("ate_mm", std::to_string(run.ate_m * 1000));
  std::printf("textureless orbit, 90 frames: ATE %.2f mm, %d of %d frames held by depth\n", run.ate_m * 1000,
              run.depth_held, run.frames);
}

TEST(TexturelessTracking, FiveTimesSparserFramesAreTrackedToo) {
  const auto scene = textureless_desk();
  const OrbitRun run = track_orbit(scene, 5, true);  // 10.5 cm, 10 deg apart
  EXPECT_EQ(run.lost, 0);
  EXPECT_LE(run.ate_m, 0.01) << "ATE " << run.ate_m * 1000 << " mm";
  std::printf("textureless orbit, 18 frames: ATE %.2f mm, %d of %d frames held by depth\n", run.ate_m * 1000,
              run.depth_held, run.frames);
}

TEST(TexturelessTracking, WithoutDepthTheSparseOrbitIsLostOrDrifts) {
  const auto scene = textureless_desk();
  const OrbitRun run = track_orbit(scene, 5, false);
  EXPECT_TRUE(run.lost > 0 || run.ate_m > 0.01) << "lost " << run.lost << " ATE " << run.ate_m * 1000 << " mm";
  std::printf("textureless orbit, 18 frames, colour only: ATE %.2f mm, %d lost\n", run.ate_m * 1000, run.lost);
}
