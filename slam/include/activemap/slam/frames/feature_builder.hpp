#pragma once
// Builds FrameFeatures from an RgbdFrame: grey image, ORB, depth at every keypoint
// (nearest pixel; 0 or non-finite = none), undistortion of keypoints and lines,
// back-projection.
#include "activemap/slam/frames/frame_features.hpp"
#include "activemap/slam/frames/line_extractor.hpp"
#include "activemap/slam/frames/orb_extractor.hpp"

namespace activemap::slam {

struct FeatureOptions {
  OrbOptions orb;
  LineOptions lines;
  bool detect_lines = true;
  double min_depth_m = 0.1, max_depth_m = 6.0;  // depth outside is treated as invalid
};

// Moves the depth of every keypoint from the depth image's time to the colour image's:
// T_rgb_depth is the camera motion between the two (X_rgb = T_rgb_depth X_depth). Each
// keypoint's point X_d = backproject(uv, d) becomes X_r = T_rgb_depth X_d and the keypoint
// keeps its pixel with the depth z(X_r) (exact for motion along the optical axis, first
// order for smooth surfaces otherwise).
void compensate_depth_time(FrameFeatures* f, const PinholeCamera& K, const Isometry3& T_rgb_depth);

// The motion `step` scaled by s: rotation angle and translation times s (the camera's
// pose at a fraction s of a constant-velocity step; first order in the translation).
Isometry3 scaled_motion(const Isometry3& step, double s);

// Moves every keypoint of a rolling-shutter image to the time of its first row. Row v
// (distorted pixel row of the keypoint) is exposed at (v / K.height) readout_s after the
// first; the camera moves by `motion` (X_before = motion X_after) every motion_dt seconds
// at constant velocity. For keypoint i of `raw`, X_row = backproject(uv, depth) (the median
// depth of the frame when it has none), X_first = scaled_motion(motion, t_row / motion_dt)
// X_row, and f's uv (and depth, p_camera where measured) become those of X_first. `f` must
// have raw's keypoints; raw is the frame before compensation (so that it can be redone with
// a better motion). Nothing happens when readout_s or motion_dt is 0.
void compensate_rolling_shutter(FrameFeatures* f, const FrameFeatures& raw, const PinholeCamera& K, double readout_s,
                                const Isometry3& motion, double motion_dt);

class FeatureBuilder {
 public:
  explicit FeatureBuilder(FeatureOptions options = {});
  // Never throws on bad images: an empty or non-8-bit colour image gives no features, a
  // depth image of another size gives no depth. `gray`, when given, gets the grey image the
  // features came from (empty when there was none), for build_lines later.
  FrameFeatures build(const RgbdFrame& frame, cv::Mat* gray = nullptr) const;
  // The line segments of the frame's grey image (FastLineDetector), undistorted as the
  // keypoints are; what build() puts in FrameFeatures::lines when options.detect_lines.
  std::vector<LineSegment2> build_lines(const RgbdFrame& frame, const cv::Mat& gray) const;
  const FeatureOptions& options() const { return options_; }

 private:
  FeatureOptions options_;
  OrbExtractor orb_;
};

}  // namespace activemap::slam
