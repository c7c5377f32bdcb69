// The tracker on a synthetic textured room with a known camera path: accuracy in the world
// frame of the first frame's prior, with and without priors, tracking loss and
// relocalisation, and bad frames.
#include <gtest/gtest.h>

#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/tracking/tracker.hpp"
#include "synthetic_scene.hpp"

using namespace activemap::slam;
using namespace activemap::slam::tracking;

namespace {
constexpr int kFrames = 14;
const PinholeCamera kK{320, 240, 262.5, 262.5, 159.5, 119.5};

using CameraPath = Isometry3 (*)(double);

// Frame i of a path (0.05 path units per frame), with a 1 mm / 1 mrad prior at the truth
// when asked (always on the first frame: the world anchor).
RgbdFrame frame_on(CameraPath path, const activemap::testing::SyntheticRoom& room, int i, bool prior) {
  const Isometry3 T = path(0.05 * i);
  RgbdFrame f = room.render(T, i / 30.0, static_cast<uint64_t>(i), kK);
  if (prior || i == 0) {
    f.prior = OdometryPrior{};
    f.prior->T_world_camera = T;
    f.prior->covariance.setZero();
    f.prior->covariance.diagonal() << 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6;  // 1 mrad, 1 mm
  }
  return f;
}

RgbdFrame frame_at(const activemap::testing::SyntheticRoom& room, int i, bool prior) {
  return frame_on(activemap::testing::room_path, room, i, prior);
}

double max_error(const Tracker& t, CameraPath path = activemap::testing::room_path) {
  const auto poses = t.final_poses();
  double worst = 0.0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Isometry3 T = path(0.05 * static_cast<double>(t.records()[i].index));
    worst = std::max(worst, (poses[i].translation() - T.translation()).norm());
  }
  return worst;
}
}  // namespace

// The synthetic depth is exact: tell the tracker so (the default is looser, for Kinects).
TrackerOptions exact_depth() {
  TrackerOptions o;
  o.refine.depth_noise = {0.001, 0.001};
  o.ba.depth_noise = {0.001, 0.001};
  return o;
}

TEST(Tracker, TracksASyntheticPathInTheFirstFramesWorld) {
  const activemap::testing::SyntheticRoom room;
  Tracker tracker(exact_depth());
  for (int i = 0; i < kFrames; ++i) {
    const TrackResult r = tracker.track(frame_at(room, i, false));
    EXPECT_TRUE(r.state == TrackingState::kTracking || r.state == TrackingState::kInitialised)
        << i << " " << state_name(r.state) << " " << r.note;
    EXPECT_FALSE(r.note.empty() && r.state == TrackingState::kSkipped);
  }
  EXPECT_LT(max_error(tracker), 0.005);
  EXPECT_GE(tracker.map().keyframes().size(), 2u);
  // Lines are not part of tracking: detected on demand, the same as the feature builder's.
  EXPECT_TRUE(tracker.last_features().lines.empty());
  ASSERT_FALSE(tracker.last_lines().empty());
  EXPECT_EQ(&tracker.last_lines(), &tracker.last_lines());  // detected once
  const auto f = FeatureBuilder().build(frame_at(room, kFrames - 1, false));
  ASSERT_EQ(tracker.last_lines().size(), f.lines.size());
  for (size_t i = 0; i < f.lines.size(); ++i) {
    EXPECT_EQ(tracker.last_lines()[i].a, f.lines[i].a);
    EXPECT_EQ(tracker.last_lines()[i].b, f.lines[i].b);
  }
  TrackerOptions no_lines = exact_depth();
  no_lines.features.detect_lines = false;
  Tracker without(no_lines);
  without.track(frame_at(room, 0, false));
  EXPECT_TRUE(without.last_lines().empty());
}

TEST(Tracker, PriorKeepsTheErrorSmall) {
  const activemap::testing::SyntheticRoom room;
  Tracker tracker;
  for (int i = 0; i < kFrames; ++i) tracker.track(frame_at(room, i, true));
  EXPECT_LT(max_error(tracker), 0.002);
}

TEST(Tracker, LossFallsBackToThePriorThenRelocalises) {
  const activemap::testing::SyntheticRoom room;
  TrackerOptions o;
  o.depth.enabled = false;  // colour alone: a blank frame is lost
  Tracker tracker(o);
  for (int i = 0; i < 6; ++i) tracker.track(frame_at(room, i, false));
  // A frame of a blank wall: no features. With a prior: lost, the pose is the prior.
  RgbdFrame blank = frame_at(room, 6, true);
  blank.bgr.setTo(cv::Scalar(128, 128, 128));
  const TrackResult lost = tracker.track(blank);
  EXPECT_EQ(lost.state, TrackingState::kLostPrior);
  EXPECT_TRUE(lost.T_world_camera.isApprox(blank.prior->T_world_camera));
  // The same without a prior: lost, constant-velocity guess.
  blank.prior.reset();
  blank.index = 7;
  EXPECT_EQ(tracker.track(blank).state, TrackingState::kLost);
  // Back to a textured view: found again against the keyframes.
  const TrackResult back = tracker.track(frame_at(room, 8, false));
  EXPECT_TRUE(back.state == TrackingState::kRelocalised || back.state == TrackingState::kTracking)
      << state_name(back.state);
  EXPECT_LT((back.T_world_camera.translation() - activemap::testing::room_path(0.4).translation()).norm(), 0.01);
}

TEST(Tracker, BadFramesAreSkippedNotFatal) {
  const activemap::testing::SyntheticRoom room;
  Tracker tracker;
  RgbdFrame none;
  EXPECT_EQ(tracker.track(none).state, TrackingState::kSkipped);
  // Depth of zeros before the map exists: nothing to start from.
  RgbdFrame zeros = frame_at(room, 0, false);
  zeros.depth.setTo(0.0f);
  const TrackResult z = tracker.track(zeros);
  EXPECT_EQ(z.state, TrackingState::kSkipped);
  EXPECT_FALSE(z.note.empty());
  tracker.track(frame_at(room, 1, false));  // the map starts here
  // Zero depth while tracking: tracked from the map by reprojection alone.
  RgbdFrame zeros2 = frame_at(room, 2, false);
  zeros2.depth.setTo(0.0f);
  EXPECT_NE(tracker.track(zeros2).state, TrackingState::kSkipped);
  // Depth of another size or type: skipped with a reason.
  RgbdFrame odd = frame_at(room, 3, false);
  odd.depth = cv::Mat(10, 10, CV_32F, cv::Scalar(1));
  EXPECT_EQ(tracker.track(odd).state, TrackingState::kSkipped);
  odd.depth = cv::Mat(kK.height, kK.width, CV_16U, cv::Scalar(5000));
  EXPECT_EQ(tracker.track(odd).state, TrackingState::kSkipped);
  EXPECT_EQ(tracker.records().size(), 6u);
}

namespace {
RgbdFrame corner_frame(const activemap::testing::SyntheticRoom& room, int i, bool prior) {
  return frame_on(activemap::testing::corner_path, room, i, prior);
}
}  // namespace

TEST(Tracker, DepthHoldsTheTrackThroughBlankColour) {
  // Frames whose colour is blank (no features) but whose depth sees the room: held by the
  // depth alignment against the last keyframe, not lost; back on features afterwards.
  const activemap::testing::SyntheticRoom room;
  Tracker tracker(exact_depth());
  for (int i = 0; i < 4; ++i) tracker.track(corner_frame(room, i, false));
  for (int i = 4; i < 10; ++i) {
    RgbdFrame blank = corner_frame(room, i, false);
    blank.bgr.setTo(cv::Scalar(128, 128, 128));
    const TrackResult r = tracker.track(blank);
    EXPECT_EQ(r.state, TrackingState::kTracking) << i << " " << r.note;
    EXPECT_TRUE(r.depth_tracked) << i;
    EXPECT_GT(r.depth_pairs, 1000) << i;
    EXPECT_LT((r.T_world_camera.translation() - activemap::testing::corner_path(0.05 * i).translation()).norm(), 0.003)
        << i;
  }
  const TrackResult back = tracker.track(corner_frame(room, 10, false));
  EXPECT_EQ(back.state, TrackingState::kTracking) << back.note;
  EXPECT_LT(max_error(tracker, activemap::testing::corner_path), 0.003);
}

TEST(Tracker, RelocalisesOnDepthAfterABlindFrame) {
  // A turned-away blank frame whose odometry prior is 0.5 m wrong loses the track and puts
  // the prediction far off; the next blank-colour frame on the path is found again on
  // geometry, against the keyframes.
  const activemap::testing::SyntheticRoom room;
  Tracker tracker(exact_depth());
  for (int i = 0; i < 4; ++i) tracker.track(corner_frame(room, i, false));
  Isometry3 away = activemap::testing::corner_path(0.2);
  away.linear() = away.rotation() * Eigen::AngleAxisd(3.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  RgbdFrame lost = room.render(away, 4 / 30.0, 4, kK);
  lost.bgr.setTo(cv::Scalar(128, 128, 128));
  lost.prior = OdometryPrior{};
  lost.prior->T_world_camera = away;
  lost.prior->T_world_camera.translation() += Eigen::Vector3d(0.0, 0.5, 0.0);
  EXPECT_EQ(tracker.track(lost).state, TrackingState::kLostPrior);
  RgbdFrame back = corner_frame(room, 5, false);
  back.bgr.setTo(cv::Scalar(128, 128, 128));
  const TrackResult r = tracker.track(back);
  EXPECT_EQ(r.state, TrackingState::kRelocalised) << r.note;
  EXPECT_NE(r.note.find("on depth"), std::string::npos) << r.note;
  EXPECT_LT((r.T_world_camera.translation() - activemap::testing::corner_path(0.25).translation()).norm(), 0.003);
}
