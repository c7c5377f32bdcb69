// Pose sources on cases whose answer is known: a trajectory interpolated between two poses,
// the arm's FK prior taken as the pose, the keyframe gate's thresholds, and their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/pipeline/keyframe_gate.hpp"
#include "activemap/pipeline/pose_source.hpp"

namespace activemap::pipeline {
namespace {

slam::Isometry3 pose(double x, double yaw) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.translation() = Eigen::Vector3d(x, 0.0, 1.0);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

slam::RgbdFrame frame_at(double t) {
  slam::RgbdFrame f;
  f.timestamp = t;
  return f;
}

TEST(TrajectoryPoses, InterpolatesBetweenTwoPosesAndIsExactAtTheirTimes) {
  // Given out of order: sorted by time.
  auto src = TrajectoryPoses::make({{1.04, pose(0.1, 0.2)}, {1.0, pose(0.0, 0.0)}}, "groundtruth");
  ASSERT_TRUE(src) << src.why();
  const PoseEstimate mid = src->estimate(frame_at(1.02));
  ASSERT_TRUE(mid.usable) << mid.why;
  EXPECT_NEAR(mid.T_world_camera.translation().x(), 0.05, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(mid.T_world_camera.linear()).angle(), 0.1, 1e-12);  // slerp: half the turn
  EXPECT_EQ(mid.state, "groundtruth");
  const PoseEstimate at = src->estimate(frame_at(1.04));
  ASSERT_TRUE(at.usable);
  EXPECT_LT((at.T_world_camera.matrix() - pose(0.1, 0.2).matrix()).norm(), 1e-15);
}

TEST(TrajectoryPoses, AFrameOutsideTheTrajectoryOrInAGapHasNoPose) {
  TrajectoryPoseOptions o;
  o.max_gap_s = 0.05;
  auto src = TrajectoryPoses::make({{1.0, pose(0, 0)}, {1.04, pose(0.01, 0)}, {2.0, pose(0.2, 0)}}, "groundtruth", o);
  ASSERT_TRUE(src);
  for (double t : {0.5, 1.5, 2.5}) {
    const PoseEstimate e = src->estimate(frame_at(t));
    EXPECT_FALSE(e.usable) << t;
    EXPECT_EQ(e.state, "no pose");
    EXPECT_NE(e.why.find("outside the groundtruth trajectory"), std::string::npos) << e.why;
  }
  EXPECT_TRUE(src->estimate(frame_at(1.02)).usable);
}

TEST(TrajectoryPoses, AnEmptyOrNonFiniteTrajectoryIsBadInput) {
  auto empty = TrajectoryPoses::make({}, "groundtruth");
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(empty.why().find("empty"), std::string::npos);
  slam::Isometry3 bad = pose(0, 0);
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(TrajectoryPoses::make({{1.0, bad}}, "groundtruth"));
  TrajectoryPoseOptions o;
  o.max_gap_s = 0.0;
  EXPECT_FALSE(TrajectoryPoses::make({{1.0, pose(0, 0)}}, "groundtruth", o));
}

TEST(ArmPoses, TheFramesFkPriorIsItsPoseAndAFrameWithoutOneHasNone) {
  ArmPoses arm;
  slam::RgbdFrame f = frame_at(0.0);
  const PoseEstimate none = arm.estimate(f);
  EXPECT_FALSE(none.usable);
  EXPECT_NE(none.why.find("no FK prior"), std::string::npos);
  f.prior = slam::OdometryPrior{};
  f.prior->T_world_camera = pose(0.3, 0.5);
  const PoseEstimate e = arm.estimate(f);
  ASSERT_TRUE(e.usable);
  EXPECT_EQ(e.state, "arm");
  EXPECT_TRUE(e.keyframe);  // the first
  EXPECT_EQ((e.T_world_camera.matrix() - pose(0.3, 0.5).matrix()).norm(), 0.0);
  f.prior->T_world_camera.translation().y() = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(arm.estimate(f).usable);
}

TEST(KeyframeGate, AdmitsTheFirstFrameThenEveryFiveCentimetresTenDegreesOrFifteenFrames) {
  KeyframeGate gate;
  EXPECT_TRUE(gate.admit(pose(0.0, 0.0)));
  EXPECT_FALSE(gate.admit(pose(0.04, 0.0)));
  EXPECT_TRUE(gate.admit(pose(0.051, 0.0)));   // 5.1 cm from the last keyframe
  EXPECT_FALSE(gate.admit(pose(0.051, 0.1)));  // 5.7 deg
  EXPECT_TRUE(gate.admit(pose(0.051, 0.18)));  // 10.3 deg
  int frames = 0;
  while (!gate.admit(pose(0.051, 0.18))) ++frames;
  EXPECT_EQ(frames, 14);  // the 15th frame without motion is one
}

TEST(TrackedPoses, AFrameWithoutImagesIsNotUsableAndSaysWhy) {
  TrackedPoses tracked;
  const PoseEstimate e = tracked.estimate(frame_at(0.0));
  EXPECT_FALSE(e.usable);
  EXPECT_EQ(e.state, "skipped");
  ASSERT_TRUE(e.track);
  EXPECT_NE(e.why.find("tracking skipped"), std::string::npos) << e.why;
  EXPECT_TRUE(tracked.needs_every_frame());
  TrackedPoseOptions bad;
  bad.restart_after_lost = -1;
  std::string why;
  EXPECT_FALSE(bad.validate(&why));
}

}  // namespace
}  // namespace activemap::pipeline
