#pragma once
// Line segments of a grey image with OpenCV ximgproc's FastLineDetector (Lee et al.),
// as slam::LineSegment2 (px). Deterministic.
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"

namespace activemap::slam {

struct LineOptions {
  int min_length_px = 15;        // shorter segments are dropped
  float distance_threshold = 1.41421356f;  // px from the fitted line
  double canny_low = 50, canny_high = 50;
  bool merge = false;            // FLD's own merging step
};

std::vector<LineSegment2> extract_lines(const cv::Mat& gray, const LineOptions& options = {});

}  // namespace activemap::slam
