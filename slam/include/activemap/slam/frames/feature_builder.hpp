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

class FeatureBuilder {
 public:
  explicit FeatureBuilder(FeatureOptions options = {});
  // Never throws on bad images: an empty or non-8-bit colour image gives no features, a
  // depth image of another size gives no depth.
  FrameFeatures build(const RgbdFrame& frame) const;

 private:
  FeatureOptions options_;
  OrbExtractor orb_;
};

}  // namespace activemap::slam
