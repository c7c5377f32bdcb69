#pragma once
// Calibration of the simulated detector's jitter model against a real detector: the true
// boxes of a rendered frame (from its id image), their association with the detector's
// boxes (Hungarian on 1 - IoU, IoU >= a threshold), the statistics over many frames (per
// size bin and truncation: detection rate, side errors, IoU; false positives; confusions;
// scores) and the jitter-model parameters that reproduce them (docs/simulator.md).
#include <array>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/frames/detection.hpp"

namespace activemap::hw::sim {

// The true box of a visible object, with the jitter model's convention: tight inclusive
// pixel bounds of its visible pixels.
struct TrueBox {
  std::string class_name;
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // px
  int pixels = 0;                          // visible pixels
  bool truncated = false;                  // touches the border, or its solid leaves the image
  double width_px() const { return x2 - x1 + 1.0; }
  double height_px() const { return y2 - y1 + 1.0; }
};

// Every object id (class_of_id[id] non-empty) with at least min_pixels in `ids` (CV_16U).
// solid_outside[id] (when the vector is long enough) marks objects whose solid projects
// partly outside the image: truncated too.
std::vector<TrueBox> true_boxes(const cv::Mat& ids, const std::vector<std::string>& class_of_id, int min_pixels,
                                const std::vector<bool>& solid_outside = {});

// Whether a corner of the object's solid (cuboid corners; a cylinder's rims sampled every
// 15 deg) projects outside the image or lies behind the camera.
bool solid_leaves_image(const SceneObject& o, const slam::Isometry3& T_world_object,
                        const slam::Isometry3& T_world_camera, const slam::PinholeCamera& K);

// IoU of a true box (inclusive bounds, +1 px) and a detection (continuous corners).
double box_iou(const TrueBox& t, const slam::Detection& d);

enum class SizeBin { kSmall, kMedium, kLarge };  // true box height < 50, 50-120, > 120 px
SizeBin size_bin(double height_px);
const char* size_bin_name(SizeBin b);  // "<50", "50-120", ">120"

struct ErrorSummary {
  int n = 0;
  double mean = 0, sd = 0, median_abs = 0, p90_abs = 0;
};
ErrorSummary summarise(const std::vector<double>& values);

// One group of true boxes (a size bin and truncation, or all).
struct CellStats {
  std::string label;
  int truths = 0, detected = 0;
  double detection_rate() const { return truths > 0 ? static_cast<double>(detected) / truths : 0.0; }
  std::array<ErrorSummary, 4> side;      // x1, y1, x2, y2: detection - truth, px
  std::array<ErrorSummary, 4> side_rel;  // the same / true box width (x) or height (y)
  ErrorSummary iou;                      // of the matched pairs (mean, sd; median_abs = median)
};

struct DetectorStats {
  int frames = 0;
  double iou_threshold = 0.3;
  std::vector<CellStats> cells;  // per size bin x {not truncated, truncated}, then "all"
  int false_positives = 0;
  double false_positives_per_image() const { return frames > 0 ? static_cast<double>(false_positives) / frames : 0.0; }
  ErrorSummary fp_width, fp_height;  // px
  std::vector<double> fp_sides_px;   // every false positive's width and height
  std::vector<double> abs_side_errors_px;  // |e| of every side of every matched pair
  std::map<std::string, std::map<std::string, int>> confusion;  // true class -> detected ("missed")
  ErrorSummary tp_score, fp_score;
  int min_detected_pixels = 0;       // fewest visible pixels of a detected object (0 = none)
  double min_detected_height_px = 0;
  std::map<std::string, int> fp_classes;
};

class DetectorStatsAccumulator {
 public:
  explicit DetectorStatsAccumulator(double iou_threshold = 0.3) : iou_threshold_(iou_threshold) {}
  // One frame: its true boxes and the detector's boxes.
  void add_frame(const std::vector<TrueBox>& truth, const std::vector<slam::Detection>& detections);
  DetectorStats stats() const;

 private:
  struct Truth {
    TrueBox box;
    bool matched = false;
    std::string detected_class;
    double score = 0, iou = 0;
    std::array<double, 4> error{};
  };
  double iou_threshold_;
  int frames_ = 0;
  std::vector<Truth> truths_;
  std::vector<slam::Detection> false_positives_;
};

// Jitter-model parameters that reproduce the statistics (the rest taken from `base`):
// jitter_px: the uniform [min, max] whose 10 and 90 % points are those of |side error|;
// miss_rate from the non-truncated boxes >= 50 px tall, miss_rate_small (small_px 50) from
// the smaller ones, miss_rate_truncated from the truncated; confusion_rate and confusions
// (each class's 4 most frequent detected classes) from the matched pairs' classes; score from the true positives; false positives per
// image, their size range (10-90 % of their sides) and score; min_pixels the smallest
// detected object's visible pixels (never below base.min_pixels).
DetectorSpec fit_jitter_model(const DetectorStats& s, const DetectorSpec& base);

// The `detector:` block of a scene file for a jitter-model spec (model jitter).
std::string detector_yaml(const DetectorSpec& d);

// stats.json / stats.md contents.
std::string stats_json(const DetectorStats& s, const DetectorStats& s_iou50, const DetectorSpec& fitted);
std::string stats_markdown(const DetectorStats& s, const DetectorStats& s_iou50, const DetectorSpec& fitted);

}  // namespace activemap::hw::sim
