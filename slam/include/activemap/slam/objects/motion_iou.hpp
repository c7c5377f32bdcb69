#pragma once
// Motion-IoU test of data association (SPEC 2.2): the object's box in the previous
// frames predicts where it is now.
//   seen at t-1 and t-2: predicted = 2 B(t-1) - B(t-2) (constant velocity), pass if IoU > 0.6;
//   seen at t-1 only:    predicted = B(t-1), pass if IoU > 0.5;
//   not seen at t-1:     no motion evidence, fail.
#include <optional>

#include "activemap/slam/objects/image_box.hpp"

namespace activemap::slam::objects {

struct MotionIouOptions {
  double min_iou_predicted = 0.6;  // strict ">"
  double min_iou_previous = 0.5;   // strict ">"
};

struct MotionIouResult {
  bool pass = false;
  double iou = 0.0;
  bool used_prediction = false;  // constant-velocity prediction from two frames
  bool has_history = false;      // seen at t-1
  ImageBox predicted;
};

// 2 B(t-1) - B(t-2), side by side.
ImageBox predict_box(const ImageBox& box_t1, const ImageBox& box_t2);

MotionIouResult motion_iou_test(const ImageBox& detection, const std::optional<ImageBox>& box_t1,
                                const std::optional<ImageBox>& box_t2,
                                const MotionIouOptions& options = {});

}  // namespace activemap::slam::objects
