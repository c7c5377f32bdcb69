#include "activemap/slam/frames/line_extractor.hpp"

#include <opencv2/ximgproc/fast_line_detector.hpp>

namespace activemap::slam {

std::vector<LineSegment2> extract_lines(const cv::Mat& gray, const LineOptions& options) {
  std::vector<LineSegment2> out;
  if (gray.empty() || gray.type() != CV_8U) return out;
  auto fld = cv::ximgproc::createFastLineDetector(options.min_length_px, options.distance_threshold,
                                                  options.canny_low, options.canny_high, 3, options.merge);
  std::vector<cv::Vec4f> raw;
  fld->detect(gray, raw);
  out.reserve(raw.size());
  for (const auto& l : raw) {
    LineSegment2 s;
    s.a = {l[0], l[1]};
    s.b = {l[2], l[3]};
    if (s.length() >= options.min_length_px) out.push_back(s);
  }
  return out;
}

}  // namespace activemap::slam
