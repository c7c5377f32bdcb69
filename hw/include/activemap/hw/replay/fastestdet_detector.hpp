#pragma once
// A real 2D detector for recorded frames: FastestDet (COCO-80, ONNX) through OpenCV DNN.
// Input: the image resized to 352x352, BGR scaled to [0, 1]. Output 1x85x22x22: per grid
// cell an objectness probability, 4 box values (x/y offsets through tanh, width/height
// through a sigmoid, relative to the image) and 80 class probabilities. A cell scores
// obj^0.6 * cls^0.4; boxes above the score threshold go through per-class NMS.
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "activemap/slam/frames/detection.hpp"

namespace activemap::hw::replay {

struct FastestDetOptions {
  std::filesystem::path model;       // .onnx; empty = assets/detector/FastestDet.onnx
  std::filesystem::path class_names; // one name a line; empty = coco.names beside the model
  double score_threshold = 0.55;
  double nms_iou = 0.45;
  int input_size = 352;              // px, square
};

class DetectorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FastestDetDetector {
 public:
  explicit FastestDetDetector(FastestDetOptions options = {});  // throws DetectorError
  ~FastestDetDetector();
  FastestDetDetector(const FastestDetDetector&) = delete;
  FastestDetDetector& operator=(const FastestDetDetector&) = delete;

  // Detections in pixel coordinates of `bgr` (CV_8UC3); throws DetectorError on a bad image.
  std::vector<slam::Detection> detect(const cv::Mat& bgr);
  const std::vector<std::string>& class_names() const { return names_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FastestDetOptions options_;
  std::vector<std::string> names_;
};

}  // namespace activemap::hw::replay
