#pragma once
// A 2D object detection in one image (SPEC section 1).
#include <opencv2/core.hpp>
#include <string>

namespace activemap::slam {

struct Detection {
  std::string class_name;
  double score = 0.0;        // in [0, 1]
  double x1 = 0, y1 = 0;     // top-left corner, px (inclusive)
  double x2 = 0, y2 = 0;     // bottom-right corner, px (inclusive)
  bool truncated = false;    // the box touches the image border
  cv::Mat mask;              // optional CV_8U, image size, 255 inside the object
};

}  // namespace activemap::slam
