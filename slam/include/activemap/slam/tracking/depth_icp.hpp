#pragma once
// Dense geometric tracking on the depth image: projective point-to-plane ICP, coarse to
// fine over a DepthPyramid (the idea of the geometric term of Open3D's hybrid RGB-D
// odometry; the implementation is ours). The current frame's points are moved into the
// reference frame by the pose estimate, projected into the reference image and paired
// with the vertex and normal there; Gauss-Newton with Huber weights on the point-to-plane
// distances. The result carries the information matrix of the pose in the parametrisation
// of OdometryPrior (rotation error in the camera frame, translation in the world frame), so
// it can enter the feature-based refinement as one more Gaussian term.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/tracking/depth_pyramid.hpp"

namespace activemap::slam::tracking {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// One point-to-plane pairing and its residual (m):
//   r = n_w . (R p_c + t - v_w)
// with the current point p_c (camera frame), the reference vertex v_w and normal n_w (world
// frame) and the pose T_world_camera = (R, t). The Jacobian with respect to the update
// R <- R Exp(dw) (dw in the camera frame), t <- t + dt (world frame), in the order [dw; dt]:
//   J = [ (p_c x (R^T n_w))^T , n_w^T ]
struct PointToPlane {
  Eigen::Vector3d p_c, v_w, n_w;
  double residual(const Isometry3& T_world_camera) const;
  Eigen::Matrix<double, 1, 6> jacobian(const Isometry3& T_world_camera) const;
};

// T <- (R Exp(dw), t + dt), delta = [dw; dt].
Isometry3 apply_pose_update(const Isometry3& T_world_camera, const Vector6& delta);

struct DepthIcpOptions {
  std::vector<int> iterations{10, 6, 4};              // per level, finest first
  std::vector<double> max_distance_m{0.03, 0.08, 0.16};  // pairing gate per level, finest first
  double max_normal_angle_rad = 0.52;                 // about 30 deg
  int pixel_stride = 1;                               // every n-th pixel of a level
  double sigma_a_m = 0.002, sigma_b_per_m = 0.003;    // point-to-plane noise: a + b z^2 (m)
  double huber = 2.0;                                 // in sigma units
  double min_inlier_fraction = 0.25;                  // of the current frame's points with a normal
  int min_inliers = 300;                              // at the finest level
  double min_eigenvalue = 50.0;                       // of the information matrix (1/m^2, 1/rad^2) after scaling
  // Neighbouring pixels are not independent (and the model has errors): the information is
  // scaled to this many samples. Calibrated on the textureless simulated orbit (dense frames,
  // where ORB corners on object silhouettes bias the features) and checked on TUM fr1
  // (docs/tracking.md, "Depth").
  double effective_samples = 20000.0;
  double converged_step = 1e-6;                       // |delta| (rad and m) that ends a level
};

struct DepthIcpResult {
  bool ok = false;                 // enough pairs, well conditioned, converged to finite values
  Isometry3 T_world_camera = Isometry3::Identity();
  Matrix6 information = Matrix6::Zero();  // of the pose, OdometryPrior parametrisation, order [rot; trans]
  int inliers = 0;                 // pairs at the finest level in the last iteration
  int candidates = 0;              // current points with a normal at the finest level
  double inlier_fraction = 0.0;
  double rms_m = 0.0;              // point-to-plane rms of the inliers, m
  double min_eigenvalue = 0.0;     // of `information`
  const char* why = "";            // why not ok
};

// Aligns `current` (taken at T_world_camera, first guess T_initial) to `reference` (taken at
// T_world_reference). Both pyramids must have the same number of levels and sizes.
DepthIcpResult align_depth(const DepthPyramid& reference, const Isometry3& T_world_reference,
                           const DepthPyramid& current, const Isometry3& T_initial,
                           const DepthIcpOptions& options = {});

}  // namespace activemap::slam::tracking
