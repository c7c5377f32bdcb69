#pragma once
// pipeline::TrackingSession: the camera's path through a stream of RGB-D frames
// (`activemap track`): every frame of the source goes to the pose source; a frame the
// source cannot read is logged and passed over. With an evaluation, the true pose of each
// frame it knows is kept beside the estimate.
#include <cstdint>
#include <string>
#include <vector>

#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/evaluation.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"

namespace activemap::pipeline {

struct TrackedFrame {  // one line of tracking.txt
  double timestamp = 0.0;
  uint64_t index = 0;
  std::string state;
  int features = 0, matches = 0, inliers = 0;
  bool keyframe = false;
  double track_ms = 0.0, ba_ms = 0.0;
  std::string note;
  double track_cpu_ms = 0.0;  // the tracking thread's CPU time
  bool usable = false;        // the pose source gave a trustworthy pose
};

class TrackingSession {
 public:
  // The sources and the evaluation (optional) must outlive the session.
  TrackingSession(hw::FrameSource& frames, PoseSource& poses, const Evaluation* evaluation = nullptr);

  // One frame of the source; false when it has ended.
  bool step();
  void run();

  const std::vector<TrackedFrame>& log() const { return log_; }
  int bad_frames() const { return bad_frames_; }
  // Every frame's pose as finally known (the pose source's final trajectory, else the
  // estimates of the frames that had one).
  std::vector<slam::eval::StampedPose> trajectory() const;
  // The true poses the evaluation knew, by frame time.
  const std::vector<slam::eval::StampedPose>& truth() const { return truth_; }
  double frames_s() const { return frames_s_; }

 private:
  hw::FrameSource& frames_;
  PoseSource& poses_;
  const Evaluation* evaluation_;
  std::vector<TrackedFrame> log_;
  std::vector<slam::eval::StampedPose> estimates_, truth_;
  int bad_frames_ = 0;
  double frames_s_ = 0.0;
};

}  // namespace activemap::pipeline
