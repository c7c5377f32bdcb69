#include "activemap/pipeline/keyframe_gate.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace activemap::pipeline {

bool KeyframeGateOptions::validate(std::string* why) const {
  if (!(max_translation_m > 0.0) || !(max_rotation_rad > 0.0) || !std::isfinite(max_translation_m) ||
      !std::isfinite(max_rotation_rad) || max_frames < 1) {
    *why = "keyframes: max_translation_m and max_rotation_rad must be finite and > 0, max_frames >= 1";
    return false;
  }
  return true;
}

bool KeyframeGate::admit(const slam::Isometry3& T) {
  ++frames_since_;
  bool key = !have_last_ || frames_since_ >= options_.max_frames;
  if (!key) {
    const slam::Isometry3 d = T_last_.inverse() * T;
    key = d.translation().norm() >= options_.max_translation_m ||
          Eigen::AngleAxisd(d.linear()).angle() >= options_.max_rotation_rad;
  }
  if (key) {
    have_last_ = true;
    T_last_ = T;
    frames_since_ = 0;
  }
  return key;
}

}  // namespace activemap::pipeline
