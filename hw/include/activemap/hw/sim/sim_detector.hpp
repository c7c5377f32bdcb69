#pragma once
// The simulated 2D detector: boxes (and masks) from the rendered instance ids, with the
// detector noise of the scene: box jitter, misses, class confusion, scores, truncation
// at the image border. Seeded; the same inputs give the same detections.
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/frames/detection.hpp"

namespace activemap::hw::sim {

struct IdStatistics {
  uint16_t id = 0;
  int pixels = 0;
  int u_min = 0, v_min = 0, u_max = -1, v_max = -1;  // tight inclusive pixel bounds
};

// Pixel count and tight bounds of every non-zero id, sorted by id.
std::vector<IdStatistics> id_statistics(const cv::Mat& ids);

struct SimDetectorOptions {
  bool with_masks = true;
  bool noise = true;  // false: exact tight boxes, true classes, every object with >= min_pixels
};

// `class_of_id[id]` is the class name of instance `id` (empty = not an object, e.g. the desk).
std::vector<slam::Detection> detect_from_ids(const cv::Mat& ids,
                                             const std::vector<std::string>& class_of_id,
                                             const DetectorSpec& spec,
                                             const SimDetectorOptions& options, uint64_t seed);

// The real detector's boxes made scene-like: names mapped by spec.classes (non-empty map:
// names not in it dropped), boxes of which more than half the pixels (by the id image) are
// the arm dropped, no masks, `truncated` when the box touches the border.
std::vector<slam::Detection> filter_onnx_detections(std::vector<slam::Detection> detections,
                                                    const cv::Mat& ids, const DetectorSpec& spec);

}  // namespace activemap::hw::sim
