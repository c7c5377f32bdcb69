#pragma once
// A synthetic organised Kinect-like cloud by ray casting (640x480, fx = fy = 525): a table
// (z = 0 in the world, label 1), an upright box (label 20) and an upright cylinder
// (label 30), seen from above and in front; points in the camera frame (OpenCV axes),
// NaN (label 0) where a ray hits nothing. Depth noise: Gaussian, sigma_m.
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::testing {

struct SyntheticScene {
  Eigen::Vector3d box_centre{-0.12, 0.05, 0.06};
  double box_yaw = 20.0 * 3.14159265358979323846 / 180.0;
  Eigen::Vector3d box_half{0.06, 0.04, 0.06};
  Eigen::Vector2d cyl_centre{0.12, 0.02};
  double cyl_radius = 0.04, cyl_height = 0.15;
  double table_half = 0.5;  // the table is the square |x|, |y| <= table_half
  Eigen::Vector3d eye{0.0, -0.7, 0.55};
  Eigen::Vector3d target{0.0, 0.0, 0.05};
};

struct SyntheticCloud {
  int width = 640, height = 480;
  std::vector<Eigen::Vector3f> points;
  std::vector<uint32_t> labels;
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();
};

inline SyntheticCloud ray_cast(const SyntheticScene& s, double sigma_m = 0.0, unsigned seed = 1) {
  SyntheticCloud out;
  slam::camera_look_at(s.eye, s.target, &out.T_world_camera);
  const slam::PinholeCamera K;
  const Eigen::Matrix3d R = out.T_world_camera.linear();
  const Eigen::Matrix3d Rb = slam::rotation_from_rpy(0, 0, s.box_yaw);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m > 0 ? sigma_m : 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const Eigen::Vector3d dir = R * K.backproject(u, v, 1.0).normalized();
      double best = inf;
      uint32_t label = 0;
      // Table.
      if (dir.z() < 0.0) {
        const double t = -s.eye.z() / dir.z();
        const Eigen::Vector3d p = s.eye + t * dir;
        if (std::abs(p.x()) <= s.table_half && std::abs(p.y()) <= s.table_half) best = t, label = 1;
      }
      // Box: slabs in its frame.
      {
        const Eigen::Vector3d o = Rb.transpose() * (s.eye - s.box_centre), d = Rb.transpose() * dir;
        double t0 = -inf, t1 = inf;
        for (int k = 0; k < 3; ++k) {
          if (std::abs(d[k]) < 1e-12) {
            if (std::abs(o[k]) > s.box_half[k]) t0 = inf;
            continue;
          }
          double a = (-s.box_half[k] - o[k]) / d[k], b = (s.box_half[k] - o[k]) / d[k];
          if (a > b) std::swap(a, b);
          t0 = std::max(t0, a);
          t1 = std::min(t1, b);
        }
        if (t0 <= t1 && t0 > 0.0 && t0 < best) best = t0, label = 20;
      }
      // Cylinder: side and top cap.
      {
        const Eigen::Vector2d o = s.eye.head<2>() - s.cyl_centre, d = dir.head<2>();
        const double a = d.squaredNorm(), b = 2.0 * o.dot(d), c = o.squaredNorm() - s.cyl_radius * s.cyl_radius;
        const double disc = b * b - 4 * a * c;
        if (disc >= 0.0 && a > 0.0) {
          const double t = (-b - std::sqrt(disc)) / (2 * a);
          const double z = s.eye.z() + t * dir.z();
          if (t > 0.0 && z >= 0.0 && z <= s.cyl_height && t < best) best = t, label = 30;
        }
        if (dir.z() < 0.0) {
          const double t = (s.cyl_height - s.eye.z()) / dir.z();
          const Eigen::Vector3d p = s.eye + t * dir;
          if ((p.head<2>() - s.cyl_centre).norm() <= s.cyl_radius && t < best) best = t, label = 30;
        }
      }
      if (label == 0) {
        out.points.emplace_back(nan, nan, nan);
      } else {
        const Eigen::Vector3d pc = out.T_world_camera.inverse() * (s.eye + best * dir);
        double z = pc.z();
        if (sigma_m > 0) z += noise(rng);
        out.points.push_back(K.backproject(u, v, z).cast<float>());
      }
      out.labels.push_back(label);
    }
  return out;
}

}  // namespace activemap::testing
