#pragma once
// Synthetic boxes, cameras and observations for the object-module tests.
#include <numbers>
#include <random>
#include <vector>

#include "activemap/slam/frames/line_segment.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/objects/oriented_box.hpp"
#include "activemap/slam/objects/projected_iou.hpp"

namespace activemap::slam::objects::test {

constexpr double kDeg = std::numbers::pi / 180.0;

inline OrientedBox upright_box(const Eigen::Vector3d& centre, double yaw,
                               const Eigen::Vector3d& half) {
  OrientedBox b;
  b.centre = centre;
  b.R_world_object = rotation_from_rpy(0, 0, yaw);
  b.half_extents = half;
  return b;
}

// Uniform points on the five faces (no bottom) of the box, Gaussian noise sigma (m).
inline std::vector<Eigen::Vector3d> face_points(const OrientedBox& b, int per_face, double sigma,
                                                std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, sigma > 0 ? sigma : 1.0);
  std::vector<Eigen::Vector3d> pts;
  const Eigen::Vector3d& h = b.half_extents;
  for (int face = 0; face < 5; ++face) {
    for (int i = 0; i < per_face; ++i) {
      Eigen::Vector3d l(u(rng) * h.x(), u(rng) * h.y(), u(rng) * h.z());
      if (face == 0) l.x() = h.x();
      if (face == 1) l.x() = -h.x();
      if (face == 2) l.y() = h.y();
      if (face == 3) l.y() = -h.y();
      if (face == 4) l.z() = h.z();
      Eigen::Vector3d p = b.centre + b.R_world_object * l;
      if (sigma > 0) p += Eigen::Vector3d(n(rng), n(rng), n(rng));
      pts.push_back(p);
    }
  }
  return pts;
}

// A camera at `eye` looking at `target`.
inline Isometry3 look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Isometry3 T;
  camera_look_at(eye, target, &T);
  return T;
}

// Four views around the box, `distance` away and `height` above it.
inline std::vector<Isometry3> views_around(const Eigen::Vector3d& target, double distance,
                                           double height) {
  std::vector<Isometry3> out;
  for (int k = 0; k < 4; ++k) {
    const double a = (30.0 + 90.0 * k) * kDeg;
    out.push_back(look_at(
        target + Eigen::Vector3d(distance * std::cos(a), distance * std::sin(a), height), target));
  }
  return out;
}

// The box's 12 edges projected into the camera, as segments.
inline std::vector<LineSegment2> projected_edges(const OrientedBox& b,
                                                 const Isometry3& T_world_camera,
                                                 const PinholeCamera& cam) {
  std::vector<LineSegment2> out;
  const auto c = b.corners_world();
  const Isometry3 T_cw = T_world_camera.inverse();
  for (const auto& [i, j] : kBoxEdges) {
    const auto a = cam.project(T_cw * c[i]);
    const auto e = cam.project(T_cw * c[j]);
    if (a && e) out.push_back({*a, *e});
  }
  return out;
}

}  // namespace activemap::slam::objects::test
