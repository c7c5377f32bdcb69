// The simulated sequence: the scripted paths, the arm prior near the truth with a
// consistent covariance, and tracking of a short orbit in the arm base frame.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/camera_path.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/slam/tracking/tracker.hpp"

using namespace activemap;

namespace {
hw::sim::Scene default_scene() {
  return hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/default.yaml");
}
}  // namespace

TEST(CameraPath, OrbitLooksAtTheDeskCentreAndInitVisitsTheFourViews) {
  const auto scene = default_scene();
  const auto orbit = hw::sim::camera_path(scene, "orbit");
  ASSERT_TRUE(orbit);
  EXPECT_EQ(orbit->size(), 90u);
  const Eigen::Vector3d target(scene.desk.centre.x(), scene.desk.centre.y(), scene.desk.height);
  for (const auto& T : *orbit) {
    const Eigen::Vector3d to = (target - T.translation()).normalized();
    EXPECT_GT(to.dot(T.rotation().col(2)), 0.9999);
  }
  const auto init = hw::sim::camera_path(scene, "init", {.frames = 31});
  ASSERT_TRUE(init);
  EXPECT_EQ(init->size(), 31u);
  EXPECT_FALSE(hw::sim::camera_path(scene, "spiral"));
}

// The ring (issue 15): around the cabinet's true box, 35 deg up, every camera looking at its
// centre from the distance where its bounding sphere fills 60 % of the image height.
TEST(CameraPath, RingCirclesTheObjectsAtTheDistanceTheyFillTheImage) {
  const auto scene =
      hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/cabinet.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  const auto ring = hw::sim::camera_path(scene, "ring");
  ASSERT_TRUE(ring);
  EXPECT_EQ(ring->size(), 24u);
  const Eigen::Vector3d centre(2.0, 0.0, 0.275);  // the cabinet's, standing on the floor
  const double radius = 0.5 * Eigen::Vector3d(0.80, 0.45, 0.55).norm();
  const double distance = radius / std::tan(0.6 * std::atan(240.0 / 525.0));
  for (const auto& T : *ring) {
    const Eigen::Vector3d to = centre - T.translation();
    EXPECT_NEAR(to.norm(), distance, 1e-6);
    EXPECT_GT(to.normalized().dot(T.rotation().col(2)), 0.9999);
    EXPECT_NEAR(std::asin(-to.normalized().z()), 35.0 * std::numbers::pi / 180.0, 1e-6);
  }
  EXPECT_NEAR(distance, 2.03, 0.01);
  EXPECT_EQ(hw::sim::camera_path(scene, "ring", {.frames = 8})->size(), 8u);
}

TEST(SimSequence, PriorIsNearTheTruthAndItsCovarianceIsConsistent) {
  const auto scene = default_scene();
  hw::replay::SimSequenceOptions o;
  o.frames = 90;
  hw::replay::SimSequence seq(scene, o);
  EXPECT_EQ(seq.size(), std::optional<size_t>(90));
  auto f0 = seq.next();
  ASSERT_TRUE(f0.ok());
  EXPECT_EQ(f0.index, 0u);
  ASSERT_TRUE(f0.frame.prior);
  const auto& C = f0.frame.prior->covariance;
  const double sigma_pos = std::sqrt(C.diagonal().tail<3>().sum());
  const double err = (f0.frame.prior->T_world_camera.translation() - seq.path()[0].translation()).norm();
  EXPECT_GT(sigma_pos, 1e-5);
  EXPECT_LT(sigma_pos, 0.01);
  EXPECT_LT(err, 5 * sigma_pos + 1e-4);
  EXPECT_EQ(C, C.transpose());
  EXPECT_FALSE(f0.frame.bgr.empty());
  EXPECT_EQ(f0.frame.depth.type(), CV_32F);
}

TEST(SimSequence, ShortOrbitIsTrackedInTheArmBaseFrame) {
  const auto scene = default_scene();
  hw::replay::SimSequenceOptions o;
  o.frames = 90;  // 4 deg per frame
  hw::replay::SimSequence seq(scene, o);
  slam::tracking::TrackerOptions to;
  to.use_prior = false;  // the first frame's prior anchors the world
  slam::tracking::Tracker tracker(to);
  double worst = 0.0;
  std::vector<slam::Isometry3> truth;
  for (size_t i = 0; i < 10; ++i) {
    auto f = seq.next();
    ASSERT_TRUE(f.ok());
    ASSERT_EQ(f.frame.index, i);
    truth.push_back(seq.path()[i]);
    const auto r = tracker.track(f.frame);
    EXPECT_NE(r.state, slam::tracking::TrackingState::kLost) << i;
  }
  const auto poses = tracker.final_poses();
  for (size_t i = 0; i < poses.size(); ++i)
    worst = std::max(worst, (poses[i].translation() - truth[i].translation()).norm());
  EXPECT_LT(worst, 0.01);
}

TEST(SimSequence, SkipPassesOverAFrameAndTheEndIsReported) {
  const auto scene = default_scene();
  hw::replay::SimSequenceOptions o;
  o.path = "init";
  o.frames = 4;
  hw::replay::SimSequence seq(scene, o);
  EXPECT_TRUE(seq.skip());
  const auto f1 = seq.next();
  ASSERT_TRUE(f1.ok());
  EXPECT_EQ(f1.frame.index, 1u);
  EXPECT_DOUBLE_EQ(f1.frame.timestamp, seq.timestamp(1));
  EXPECT_TRUE(seq.skip());
  EXPECT_TRUE(seq.next().ok());
  EXPECT_FALSE(seq.skip());
  const auto end = seq.next();
  EXPECT_EQ(end.kind, hw::FrameRead::Kind::kEnd);
  EXPECT_FALSE(end.why.empty());
}

// render_ahead: the camera on a thread of its own gives the same frames (colour, depth,
// detections, the arm prior), a skipped frame included, and the same end.
TEST(SimSequence, RenderingAheadGivesTheSameFrames) {
  const auto scene = default_scene();
  hw::replay::SimSequenceOptions o;
  o.path = "orbit";
  o.frames = 6;
  hw::replay::SimSequence plain(scene, o);
  o.render_ahead = true;
  hw::replay::SimSequence ahead(scene, o);
  EXPECT_EQ(ahead.renderer_name(), plain.renderer_name());
  for (size_t i = 0; i < 6; ++i) {
    if (i == 2) {
      EXPECT_TRUE(plain.skip());
      EXPECT_TRUE(ahead.skip());
      continue;
    }
    const auto a = plain.next(), b = ahead.next();
    ASSERT_TRUE(a.ok() && b.ok()) << i;
    EXPECT_EQ(b.frame.index, a.frame.index);
    EXPECT_EQ(b.frame.timestamp, a.frame.timestamp);
    EXPECT_EQ(cv::norm(a.frame.bgr, b.frame.bgr, cv::NORM_INF), 0.0) << i;
    EXPECT_EQ(cv::norm(a.frame.depth, b.frame.depth, cv::NORM_INF), 0.0) << i;
    ASSERT_EQ(a.frame.detections.size(), b.frame.detections.size()) << i;
    for (size_t k = 0; k < a.frame.detections.size(); ++k) {
      EXPECT_EQ(a.frame.detections[k].class_name, b.frame.detections[k].class_name);
      EXPECT_EQ(a.frame.detections[k].x1, b.frame.detections[k].x1);
      EXPECT_EQ(a.frame.detections[k].score, b.frame.detections[k].score);
    }
    ASSERT_EQ(a.frame.prior.has_value(), b.frame.prior.has_value()) << i;
    if (a.frame.prior) {
      EXPECT_TRUE(a.frame.prior->T_world_camera.isApprox(b.frame.prior->T_world_camera, 0.0)) << i;
    }
  }
  EXPECT_EQ(ahead.next().kind, hw::FrameRead::Kind::kEnd);
  EXPECT_FALSE(ahead.skip());
}
