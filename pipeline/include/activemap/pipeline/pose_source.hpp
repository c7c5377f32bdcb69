#pragma once
// pipeline::PoseSource: where a frame's camera pose (T_world_camera) comes from.
//   TrackedPoses     the tracker (slam/tracking), with the frame's pose prior when it has
//                    one; it must see every frame and chooses its own keyframes
//   TrajectoryPoses  a trajectory, e.g. a TUM folder's groundtruth.txt: the pose
//                    interpolated at the frame's timestamp (linear position, slerp rotation)
//   ArmPoses         the arm's forward kinematics: the frame's pose prior (FK of the joint
//                    readings); a frame without one has no pose
// The last two choose keyframes by the camera's motion (pipeline/keyframe_gate.hpp).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/pipeline/keyframe_gate.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"
#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/status.hpp"
#include "activemap/slam/tracking/tracker.hpp"

namespace activemap::pipeline {

struct PoseEstimate {
  bool usable = false;  // a pose the map may use
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();
  bool keyframe = false;  // the source's keyframe decision
  std::string state;      // "tracking", "lost", ..., "groundtruth", "arm", "no pose"
  std::string why;        // when !usable: why there is no trustworthy pose
  // The frame's line segments when the source has them (the tracker detects them on this
  // call, for the frames that are mapped: tracking does not need them); unset or null: the
  // mapper extracts its own. Valid until the next estimate().
  std::function<const std::vector<slam::LineSegment2>*()> lines;
  const std::vector<slam::LineSegment2>* line_segments() const { return lines ? lines() : nullptr; }
  std::optional<slam::tracking::TrackResult> track;  // TrackedPoses only
};

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual std::string name() const = 0;  // "tracked", "groundtruth", "arm"
  virtual PoseEstimate estimate(const slam::RgbdFrame& frame) = 0;
  // A tracker must see every frame; the others may be given only the frames to map.
  virtual bool needs_every_frame() const { return false; }
  // Every estimated frame's pose as finally known, when later work refines them (the
  // tracker's local bundle adjustment); nullopt: the estimates stand as given.
  virtual std::optional<std::vector<slam::eval::StampedPose>> final_trajectory() const { return std::nullopt; }
};

struct TrackedPoseOptions {
  slam::tracking::TrackerOptions tracker;
  // Lost (or only on the prior) this many frames in a row: the next frame starts a fresh
  // tracker, anchored at its prior (the world frame stays the prior's). 0: never.
  int restart_after_lost = 0;
  bool validate(std::string* why) const;
};

class TrackedPoses final : public PoseSource {
 public:
  explicit TrackedPoses(TrackedPoseOptions options = {});
  std::string name() const override { return "tracked"; }
  PoseEstimate estimate(const slam::RgbdFrame& frame) override;
  bool needs_every_frame() const override { return true; }
  // The frames of the current tracker (since the last restart) after its latest BA.
  std::optional<std::vector<slam::eval::StampedPose>> final_trajectory() const override;

  const slam::tracking::Tracker& tracker() const { return *tracker_; }
  int restarts() const { return restarts_; }

 private:
  TrackedPoseOptions options_;
  std::unique_ptr<slam::tracking::Tracker> tracker_;
  int lost_in_a_row_ = 0;
  int restarts_ = 0;
};

struct TrajectoryPoseOptions {
  double max_gap_s = 0.05;  // a frame between two trajectory poses farther apart than this has no pose
  KeyframeGateOptions keyframes;
  bool validate(std::string* why) const;
};

class TrajectoryPoses final : public PoseSource {
 public:
  // `poses` in any order (sorted here). A bad-input error when it is empty or has a
  // non-finite pose; `name` is what it is ("groundtruth").
  static Result<TrajectoryPoses> make(std::vector<slam::eval::StampedPose> poses, std::string name = "groundtruth",
                                      TrajectoryPoseOptions options = {});
  std::string name() const override { return name_; }
  PoseEstimate estimate(const slam::RgbdFrame& frame) override;
  const std::vector<slam::eval::StampedPose>& poses() const { return poses_; }

 private:
  TrajectoryPoses(std::vector<slam::eval::StampedPose> poses, std::string name, TrajectoryPoseOptions options);
  std::vector<slam::eval::StampedPose> poses_;
  std::string name_;
  TrajectoryPoseOptions options_;
  KeyframeGate gate_;
};

class ArmPoses final : public PoseSource {
 public:
  explicit ArmPoses(KeyframeGateOptions keyframes = {}) : gate_(keyframes) {}
  std::string name() const override { return "arm"; }
  PoseEstimate estimate(const slam::RgbdFrame& frame) override;

 private:
  KeyframeGate gate_;
};

}  // namespace activemap::pipeline
