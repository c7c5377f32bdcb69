#pragma once
// Camera pose from 3D-2D correspondences: OpenCV solvePnPRansac (EPnP minimal sets, seeded
// through cv::theRNG), then an iterative refinement on the inliers.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::tracking {

struct PnpOptions {
  double reprojection_px = 4.0;  // inlier threshold
  int iterations = 150;
  double confidence = 0.999;
  int min_inliers = 12;
  uint64_t seed = 1;             // cv::theRNG state for the minimal sets
};

struct PnpResult {
  bool ok = false;
  Isometry3 T_world_camera = Isometry3::Identity();
  std::vector<int> inliers;      // indices into the input
};

// p_world (m) and uv (undistorted px) of the same size; fewer than 6 -> not ok.
PnpResult solve_pnp_ransac(const std::vector<Eigen::Vector3d>& p_world, const std::vector<Eigen::Vector2d>& uv,
                           const PinholeCamera& K, const PnpOptions& options = {});

}  // namespace activemap::slam::tracking
