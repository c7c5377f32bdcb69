#include "activemap/slam/objects/motion_iou.hpp"

namespace activemap::slam::objects {

ImageBox predict_box(const ImageBox& b1, const ImageBox& b2) {
  return {2.0 * b1.x1 - b2.x1, 2.0 * b1.y1 - b2.y1, 2.0 * b1.x2 - b2.x2, 2.0 * b1.y2 - b2.y2};
}

MotionIouResult motion_iou_test(const ImageBox& detection, const std::optional<ImageBox>& box_t1,
                                const std::optional<ImageBox>& box_t2,
                                const MotionIouOptions& options) {
  MotionIouResult r;
  if (!box_t1 || !box_t1->valid()) return r;
  r.has_history = true;
  if (box_t2 && box_t2->valid()) {
    r.used_prediction = true;
    r.predicted = predict_box(*box_t1, *box_t2);
    r.iou = box_iou(detection, r.predicted);
    r.pass = r.iou > options.min_iou_predicted;
  } else {
    r.predicted = *box_t1;
    r.iou = box_iou(detection, r.predicted);
    r.pass = r.iou > options.min_iou_previous;
  }
  return r;
}

}  // namespace activemap::slam::objects
