#include "activemap/slam/mapping/object_lines.hpp"

#include <cmath>

namespace activemap::slam {

namespace {
bool near_object(const RgbdFrame& f, const Isometry3& T_wc, const TablePlane& table, const Eigen::Vector2d& p,
                 double min_height_m, int r) {
  const int u0 = static_cast<int>(std::lround(p.x())), v0 = static_cast<int>(std::lround(p.y()));
  for (int v = v0 - r; v <= v0 + r; ++v)
    for (int u = u0 - r; u <= u0 + r; ++u) {
      if (u < 0 || v < 0 || u >= f.depth.cols || v >= f.depth.rows) continue;
      const float z = f.depth.at<float>(v, u);
      if (!(z > 0.0f) || !std::isfinite(z)) continue;
      if (table.height_at(T_wc * f.K.backproject(u, v, z)) > min_height_m) return true;
    }
  return false;
}
}  // namespace

std::vector<LineSegment2> lines_off_the_table(const std::vector<LineSegment2>& lines, const RgbdFrame& frame,
                                              const Isometry3& T_wc, const TablePlane& table, double min_height_m,
                                              int radius_px) {
  std::vector<LineSegment2> out;
  if (frame.depth.empty() || frame.depth.type() != CV_32FC1 || !T_wc.matrix().allFinite()) return out;
  for (const auto& l : lines) {
    if (!l.a.allFinite() || !l.b.allFinite()) continue;
    int on = 0;
    for (int k = 0; k < 5; ++k) {
      const double t = (k + 0.5) / 5.0;
      if (near_object(frame, T_wc, table, l.a + t * (l.b - l.a), min_height_m, radius_px)) ++on;
    }
    if (on >= 3) out.push_back(l);
  }
  return out;
}

}  // namespace activemap::slam
