#pragma once
// Motion-only refinement of a camera pose (Ceres): reprojection (+ depth where measured)
// residuals with a Huber loss, and the odometry prior when given; outliers by chi-square
// are dropped between rounds. A second Gaussian term given by its information matrix (the
// depth alignment's, which may leave directions unconstrained) can join the prior.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/tracking/cost_functions.hpp"

namespace activemap::slam::tracking {

struct PoseCorrespondence {
  Eigen::Vector3d p_world;  // m
  Eigen::Vector2d uv;       // undistorted px
  double depth = 0.0;       // measured at uv, m (0 = none)
  double sigma_px = 1.0;    // keypoint scale: 1.2^octave
};

// How each round's cost is minimised: Levenberg-Marquardt written out (pose_lm.hpp, the
// default), or a Ceres problem of auto-differentiated cost functors (the former way; the same
// cost, kept as the reference the tests compare with).
enum class PoseSolver { kLevenbergMarquardt, kCeres };

struct RefineOptions {
  PoseSolver solver = PoseSolver::kLevenbergMarquardt;
  int rounds = 3;
  int iterations = 8;          // per round
  double chi2_2dof = 5.991;    // Huber and outlier threshold, reprojection only (px^2 in sigma units)
  double chi2_3dof = 7.815;    // with depth
  DepthNoise depth_noise;
  bool use_depth = true;
};

struct RefineResult {
  Isometry3 T_world_camera = Isometry3::Identity();
  std::vector<bool> inlier;
  int inliers = 0;
};

// A pose measurement with its information matrix, OdometryPrior's error parametrisation.
struct InformationPrior {
  Isometry3 T_world_camera = Isometry3::Identity();
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
};

RefineResult refine_pose(const std::vector<PoseCorrespondence>& c, const PinholeCamera& K,
                         const Isometry3& T_initial, const OdometryPrior* prior, const RefineOptions& options = {},
                         const InformationPrior* depth = nullptr);

}  // namespace activemap::slam::tracking
