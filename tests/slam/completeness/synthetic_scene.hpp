#pragma once
// Synthetic depth images for the completeness tests: upright boxes and cylinders (axis
// aligned, world frame) on the table z = 0, ray cast per pixel, independent of the code
// under test.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace synthetic {

using namespace activemap::slam;

struct Solid {
  bool cylinder = false;
  Eigen::Vector3d centre;
  Eigen::Vector3d half;  // cylinder: (r, r, h/2)
};

inline double hit(const Solid& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d p = o - s.centre;
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  auto slab = [&](int a) {
    if (std::abs(d[a]) < 1e-15) return std::abs(p[a]) <= s.half[a];
    double a0 = (-s.half[a] - p[a]) / d[a], a1 = (s.half[a] - p[a]) / d[a];
    if (a0 > a1) std::swap(a0, a1);
    t0 = std::max(t0, a0);
    t1 = std::min(t1, a1);
    return t0 <= t1;
  };
  const double none = std::numeric_limits<double>::infinity();
  if (!slab(2)) return none;
  if (s.cylinder) {
    const double r = s.half.x();
    const double A = d.x() * d.x() + d.y() * d.y(), B = p.x() * d.x() + p.y() * d.y(),
                 C = p.x() * p.x() + p.y() * p.y() - r * r;
    if (A < 1e-20) {
      if (C > 0) return none;
    } else {
      const double disc = B * B - A * C;
      if (disc < 0) return none;
      t0 = std::max(t0, (-B - std::sqrt(disc)) / A);
      t1 = std::min(t1, (-B + std::sqrt(disc)) / A);
    }
  } else if (!slab(0) || !slab(1)) {
    return none;
  }
  if (t0 > t1 || t1 <= 0) return none;
  return t0 > 0 ? t0 : none;
}

// Depth (z along the optical axis) of the nearest solid or the table at every pixel; 0 where
// the ray meets nothing.
inline RgbdFrame render(const std::vector<Solid>& solids, const Isometry3& T_wc, const PinholeCamera& K = {}) {
  RgbdFrame f;
  f.K = K;
  f.depth = cv::Mat(K.height, K.width, CV_32F, cv::Scalar(0));
  const Eigen::Vector3d o = T_wc.translation();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d d = T_wc.linear() * Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      double t = d.z() < 0 ? -o.z() / d.z() : std::numeric_limits<double>::infinity();
      for (const auto& s : solids) t = std::min(t, hit(s, o, d));
      if (std::isfinite(t)) f.depth.at<float>(v, u) = static_cast<float>(t);
    }
  return f;
}

inline Isometry3 look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Isometry3 T;
  camera_look_at(eye, target, &T);
  return T;
}

inline MapObject box_object(int id, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  MapObject o;
  o.id = id;
  o.shape = ObjectShape::cuboid;
  o.centre = centre;
  o.half_extents = half;
  return o;
}

inline MapObject cylinder_object(int id, const Eigen::Vector3d& centre, double r, double half_height) {
  MapObject o;
  o.id = id;
  o.shape = ObjectShape::cylinder;
  o.centre = centre;
  o.half_extents = Eigen::Vector3d(r, r, half_height);
  return o;
}

inline Solid solid_of(const MapObject& o) {
  return {o.shape == ObjectShape::cylinder, o.centre, o.half_extents};
}

}  // namespace synthetic
