#include "activemap/slam/mapping/occluded_sides.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::slam {

std::array<bool, 4> occluded_box_sides(const cv::Mat& depth, const objects::ImageBox& box,
                                       std::vector<double> object_depths_m,
                                       const OccludedSidesOptions& o) {
  std::array<bool, 4> out{false, false, false, false};
  if (depth.empty() || depth.type() != CV_32FC1 || !box.valid()) return out;
  object_depths_m.erase(std::remove_if(object_depths_m.begin(), object_depths_m.end(),
                                       [](double z) { return !(std::isfinite(z) && z > 0.0); }),
                        object_depths_m.end());
  if (object_depths_m.empty()) return out;
  const size_t k =
      std::min(object_depths_m.size() - 1,
               static_cast<size_t>(o.near_quantile * static_cast<double>(object_depths_m.size())));
  std::nth_element(object_depths_m.begin(),
                   object_depths_m.begin() + static_cast<std::ptrdiff_t>(k), object_depths_m.end());
  const double nearer_than = object_depths_m[k] - o.margin_m;
  const int W = depth.cols, H = depth.rows, step = std::max(1, o.stride_px);
  // Each side's strip as a pixel rectangle [u0, u1) x [v0, v1).
  const double a = o.offset_px, b = o.offset_px + o.strip_px;
  const double strips[4][4] = {
      {box.x1 - b, box.y1, box.x1 - a, box.y2},  // left
      {box.x1, box.y1 - b, box.x2, box.y1 - a},  // top
      {box.x2 + a, box.y1, box.x2 + b, box.y2},  // right
      {box.x1, box.y2 + a, box.x2, box.y2 + b},  // bottom
  };
  for (int s = 0; s < 4; ++s) {
    const int u0 = std::max(0, static_cast<int>(std::floor(strips[s][0])));
    const int v0 = std::max(0, static_cast<int>(std::floor(strips[s][1])));
    const int u1 = std::min(W, static_cast<int>(std::ceil(strips[s][2])));
    const int v1 = std::min(H, static_cast<int>(std::ceil(strips[s][3])));
    int valid = 0, nearer = 0;
    for (int v = v0; v < v1; v += step) {
      const float* row = depth.ptr<float>(v);
      for (int u = u0; u < u1; u += step) {
        const float z = row[u];
        if (!(std::isfinite(z) && z > 0.0f)) continue;
        ++valid;
        if (z < nearer_than) ++nearer;
      }
    }
    out[static_cast<size_t>(s)] = valid > 0 && nearer >= o.min_fraction * valid;
  }
  return out;
}

}  // namespace activemap::slam
