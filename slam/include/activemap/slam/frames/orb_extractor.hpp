#pragma once
// ORB keypoints and descriptors (OpenCV), spread over the image with a grid so that no
// textured corner takes every feature.
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <vector>

namespace activemap::slam {

struct OrbOptions {
  int features = 1000;         // total budget
  float scale_factor = 1.2f;   // pyramid scale between levels
  int levels = 6;              // 6, not OpenCV's 8: finer keypoints get more of the budget (fr1: 4.15 -> 3.68 mm)
  int fast_threshold = 15;     // FAST threshold (intensity levels); 10-15 give the same ATE, 20 a little worse
  int grid_cols = 8, grid_rows = 6;  // each cell keeps its share of the budget first
  double oversample = 2.0;           // corners detected per feature kept
};

class OrbExtractor {
 public:
  explicit OrbExtractor(OrbOptions options = {});
  // gray: CV_8U. Deterministic (no random choice). Empty image -> no features.
  void extract(const cv::Mat& gray, std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) const;
  const OrbOptions& options() const { return options_; }

 private:
  OrbOptions options_;
  cv::Ptr<cv::ORB> orb_;
};

}  // namespace activemap::slam
