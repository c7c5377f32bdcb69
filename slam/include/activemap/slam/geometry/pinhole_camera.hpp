#pragma once
// Pinhole intrinsics of an OpenCV camera (x right, y down, z forward); pixels, metres.
#include <Eigen/Core>
#include <optional>

namespace activemap::slam {

struct PinholeCamera {
  int width = 640;   // px
  int height = 480;  // px
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;  // px

  // Pixel of a point in the camera frame; nullopt behind the camera (z <= 0).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_c) const {
    if (p_c.z() <= 0.0) return std::nullopt;
    return Eigen::Vector2d(fx * p_c.x() / p_c.z() + cx, fy * p_c.y() / p_c.z() + cy);
  }
  // Point in the camera frame at pixel (u, v) and depth z (m).
  Eigen::Vector3d backproject(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
  bool inside(const Eigen::Vector2d& uv) const {
    return uv.x() >= 0.0 && uv.y() >= 0.0 && uv.x() < width && uv.y() < height;
  }
};

}  // namespace activemap::slam
