#pragma once
// Motion-only pose minimisation written out (no Ceres): the cost refine_pose's Ceres round
// builds, minimised by Levenberg-Marquardt with analytic Jacobians. Per frame the tracker
// refines a pose three times (3 rounds each); building a Ceres problem with one residual and
// one constant point block per correspondence cost it 12 of its 34 ms (issue 18), this about
// a tenth of that (docs/tracking.md, "Speed").
//
// Cost (T = T_world_camera = (R, t), X_c = R^T (X_w - t)):
//   1/2 sum_i rho_i(|r_i|^2) + 1/2 |e_p|^2_{Lambda_p} + 1/2 |e_d|^2_{Lambda_d}
//   r_i = [(fx x_c/z_c + cx - u) / sigma_px, (fy y_c/z_c + cy - v) / sigma_px (, (z_c - d) / sigma_z)]
//   rho_i: Huber at sqrt(chi2_3dof) with depth, sqrt(chi2_2dof) without (Ceres' HuberLoss)
//   e = [Log(R_prior^T R) (rad); t - t_prior (m)], Lambda_p = covariance^-1 (the odometry
//   prior), Lambda_d = the depth alignment's information (PSD, may be singular)
// exactly ReprojectionCost / ReprojectionDepthCost / PosePriorCost (cost_functions.hpp).
// Steps: R <- R Exp(phi), t <- t + dt; Huber by iteratively reweighted least squares;
// Levenberg-Marquardt damping on diag(J^T W J) with Ceres' defaults (radius 1e4, function
// tolerance 1e-6, parameter tolerance 1e-8).
#include <vector>

#include "activemap/slam/tracking/pose_refiner.hpp"

namespace activemap::slam::tracking {

struct PoseLmReport {
  int iterations = 0;       // LM steps tried (accepted or not)
  double initial_cost = 0.0, final_cost = 0.0;
};

// Minimises the cost above over the correspondences with active[i] (all when active is
// empty), starting from T_initial; options: rounds are ignored (the caller's), iterations
// is the step limit. A non-finite start or cost returns T_initial.
Isometry3 minimise_pose_lm(const std::vector<PoseCorrespondence>& c, const std::vector<bool>& active,
                           const PinholeCamera& K, const Isometry3& T_initial, const OdometryPrior* prior,
                           const InformationPrior* depth, const RefineOptions& options,
                           PoseLmReport* report = nullptr);

// Log of a rotation (rad, |.| <= pi) and the inverse of its right Jacobian,
// Log(R Exp(phi)) = Log(R) + Jr^-1(Log R) phi + O(phi^2).
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);
Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& phi);

}  // namespace activemap::slam::tracking
