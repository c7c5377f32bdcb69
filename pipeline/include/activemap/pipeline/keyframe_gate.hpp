#pragma once
// Keyframes for pose sources that do not choose their own (a trajectory, the arm's FK): a
// frame is a keyframe when it is the first, or the camera has moved max_translation_m or
// turned max_rotation_rad since the last keyframe, or max_frames frames have passed. The
// defaults are the tracker's (slam/tracking/keyframe_selector.hpp: 5 cm, 0.17 rad, 15 frames).
#include <string>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::pipeline {

struct KeyframeGateOptions {
  double max_translation_m = 0.05;
  double max_rotation_rad = 0.17;  // 9.7 deg
  int max_frames = 15;
  bool validate(std::string* why) const;
};

class KeyframeGate {
 public:
  explicit KeyframeGate(KeyframeGateOptions options = {}) : options_(options) {}
  // Whether a frame at T_world_camera is a keyframe; a keyframe becomes the reference.
  bool admit(const slam::Isometry3& T_world_camera);

 private:
  KeyframeGateOptions options_;
  bool have_last_ = false;
  slam::Isometry3 T_last_ = slam::Isometry3::Identity();
  int frames_since_ = 0;
};

}  // namespace activemap::pipeline
