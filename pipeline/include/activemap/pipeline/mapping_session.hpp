#pragma once
// pipeline::MappingSession: the object map from a stream of RGB-D frames (`activemap map`).
// Per frame of the source: its pose from the pose source; the frames to map (the pose
// source's keyframes, or every n-th frame) get their detections and go to the map builder
// (table plane, then the object mapper). A frame without a trustworthy pose is not mapped;
// a frame the source cannot read is logged and passed over. When the pose source need not
// see every frame, the frames that will not be mapped are skipped unread.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/evaluation.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

struct MappingOptions {
  MapBuilderOptions map;
  int map_every = 0;   // 0: the pose source's keyframes; n > 0: frames 0, n, 2n, ... of the source
  int max_frames = 0;  // stop after this many frames of the source (0: all)
  bool validate(std::string* why) const;
};

struct MappingResult {
  slam::ObjectMap map;
  int frames = 0;          // frames taken from the source (read or skipped)
  int bad_frames = 0;      // frames the source could not read
  int no_pose_frames = 0;  // frames to map without a trustworthy pose
  int mapped_frames = 0;   // frames the mapper took (after the table plane was found)
  std::vector<slam::eval::StampedPose> mapped_poses;  // the poses of the mapped frames
  std::vector<double> pose_errors_m;  // with an evaluation: |t - t_true| at the mapped frames
  std::vector<std::pair<std::string, double>> timings_s;
};

class MappingSession {
 public:
  // The sources and the evaluation (optional) must outlive the session. Bad input when the
  // options do not validate.
  static Result<std::unique_ptr<MappingSession>> create(hw::FrameSource& frames, PoseSource& poses,
                                                        hw::DetectionSource& detections,
                                                        slam::objects::ShapeTable shapes, MappingOptions options,
                                                        const Evaluation* evaluation = nullptr);
  // The same, for options already validated (invalid ones: std::invalid_argument).
  MappingSession(hw::FrameSource& frames, PoseSource& poses, hw::DetectionSource& detections,
                 slam::objects::ShapeTable shapes, MappingOptions options, const Evaluation* evaluation = nullptr);

  // One frame of the source; false when the source has ended (or max_frames is reached).
  bool step();
  // Steps to the end.
  MappingResult run();

  const MapBuilder& builder() const { return builder_; }
  MappingResult result() const;  // so far

 private:
  hw::FrameSource& frames_;
  PoseSource& poses_;
  hw::DetectionSource& detections_;
  MappingOptions options_;
  const Evaluation* evaluation_;
  MapBuilder builder_;
  MappingResult result_;
  double frames_s_ = 0.0, poses_s_ = 0.0, detect_s_ = 0.0;
  bool ended_ = false;
};

}  // namespace activemap::pipeline
