#include "ar_table_point.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace activemap::app {

namespace {
std::string pixel_text(double u, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "pixel (%g, %g)", u, v);
  return buf;
}
}  // namespace

Result<Eigen::Vector3d> table_point_at_pixel(const slam::RgbdFrame& frame,
                                             const slam::Isometry3& T_world_camera,
                                             const slam::TablePlane& table, double u, double v,
                                             double max_off_table_m) {
  const int W = frame.depth.cols, H = frame.depth.rows;
  if (!std::isfinite(u) || !std::isfinite(v) || u < 0.0 || v < 0.0 || u > W - 1 || v > H - 1)
    return Status::bad_input(pixel_text(u, v) + " is outside the first frame's " +
                             std::to_string(W) + "x" + std::to_string(H) + " image");
  if (frame.depth.type() != CV_32FC1)
    return Status::bad_input("the first frame has no metric depth image");
  const float z =
      frame.depth.at<float>(static_cast<int>(std::lround(v)), static_cast<int>(std::lround(u)));
  if (!std::isfinite(z) || !(z > 0.0f))
    return Status::bad_input(pixel_text(u, v) +
                             " of the first frame has no depth; choose a pixel on the table");
  const double n = table.normal.norm();
  if (!(n > 1e-9)) return Status::bad_input("the map's table plane has no normal");
  const Eigen::Vector3d up = table.normal / n;
  const Eigen::Vector3d p_world = T_world_camera * frame.K.backproject(u, v, z);
  const double height = up.dot(p_world) + table.d / n;
  if (std::abs(height) > max_off_table_m) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " sees a point %.3f m %s the table plane, not the table (more than %.3f m off)",
                  std::abs(height), height > 0 ? "above" : "below", max_off_table_m);
    return Status::bad_input(pixel_text(u, v) + buf);
  }
  return Eigen::Vector3d(p_world - height * up);
}

}  // namespace activemap::app
