#pragma once
// Which sides of a detection box an occluder cuts (beyond SPEC 2.6). A box whose object
// goes on behind something nearer ends where the occluder begins, not where the object
// does: the tightness term then pulls that face in, and the centre term pulls the object
// towards the visible part. In scene 7 a flat book behind a cup and a tall box lost 4 cm
// of its 12 over the object strategy's oblique views.
//
// A side is occluded when, in a strip just outside it (offset_px beyond the side,
// strip_px wide, along the side's length), at least min_fraction of the valid depths are
// nearer than the object's near depth less margin_m. The object's near depth is the
// near_quantile of its points' depths along the optical axis: its near edge, so that the
// desk just in front of a flat object (about as near as that edge) does not count.
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/slam/objects/image_box.hpp"

namespace activemap::slam {

struct OccludedSidesOptions {
  double offset_px = 2.0;
  double strip_px = 6.0;
  double margin_m = 0.02;
  double near_quantile = 0.05;
  double min_fraction = 0.3;
  int stride_px = 2;  // samples along and across the strip
};

// Sides in ImageBox order: left, top, right, bottom. `depth` CV_32F metres (0 = invalid);
// `object_depths_m` the depths of the detection's object points. All false when there is
// no depth or no object depth.
std::array<bool, 4> occluded_box_sides(const cv::Mat& depth, const objects::ImageBox& box,
                                       std::vector<double> object_depths_m,
                                       const OccludedSidesOptions& options = {});

}  // namespace activemap::slam
