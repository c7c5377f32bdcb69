#pragma once
// The depth image as geometry for dense tracking: per pyramid level a vertex map (camera
// frame, m) and a normal map (camera frame, unit, pointing towards the camera), with the
// level's intrinsics. Level 0 is the input resolution divided by 2^first_level; each next
// level halves it again. A level's depth is the mean of the valid depths of each 2x2 block
// that agree with the block's nearest one within a relative tolerance (so edges do not blur
// into phantom surfaces). Invalid pixels hold NaN.
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"

namespace activemap::slam::tracking {

struct DepthLevel {
  cv::Mat depth;    // CV_32F, m, 0 = invalid
  cv::Mat vertex;   // CV_32FC3, camera frame, m; NaN = invalid
  cv::Mat normal;   // CV_32FC3, camera frame, unit; NaN = none (invalid or at a depth edge)
  PinholeCamera K;  // of this level
};

struct DepthPyramidOptions {
  int first_level = 1;          // 0: full resolution; 1: half (640x480 -> 320x240)
  int levels = 3;               // levels built from first_level on
  double min_depth_m = 0.1;
  double max_depth_m = 6.0;
  double edge_ratio = 0.05;     // neighbours whose depths differ by more than this fraction: no normal
};

struct DepthPyramid {
  std::vector<DepthLevel> levels;  // finest first
  bool empty() const { return levels.empty(); }
  int valid_normals(size_t level) const;  // pixels of a level with a normal
};

// The pyramid of a metric depth image (CV_32F, m) with the colour camera's intrinsics K.
// An empty or wrongly typed depth image gives an empty pyramid.
DepthPyramid build_depth_pyramid(const cv::Mat& depth_m, const PinholeCamera& K, const DepthPyramidOptions& options = {});

// Intrinsics of an image downsampled by 2 (pixel centres at (i + 0.5) / 2 - 0.5).
PinholeCamera half_resolution(const PinholeCamera& K);

}  // namespace activemap::slam::tracking
