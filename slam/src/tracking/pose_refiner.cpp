#include "activemap/slam/tracking/pose_refiner.hpp"

#include <algorithm>
#include <cmath>

#include "activemap/slam/tracking/pose_lm.hpp"

namespace activemap::slam::tracking {

namespace {
// Squared normalised residual of one correspondence at a pose (params), or -1 when the
// point is behind the camera.
double chi2(const PoseCorrespondence& c, const PinholeCamera& K, const PoseParams& pose, bool with_depth,
            const DepthNoise& dn) {
  double X_c[3];
  world_to_camera(pose.data(), c.p_world.data(), X_c);
  if (X_c[2] <= 1e-6) return -1.0;
  const double du = (K.fx * X_c[0] / X_c[2] + K.cx - c.uv.x()) / c.sigma_px;
  const double dv = (K.fy * X_c[1] / X_c[2] + K.cy - c.uv.y()) / c.sigma_px;
  double e = du * du + dv * dv;
  if (with_depth) {
    const double dz = (X_c[2] - c.depth) / dn.sigma(c.depth);
    e += dz * dz;
  }
  return e;
}

// One round in Ceres over the correspondences still inliers (each point a constant block);
// false when there is nothing to solve.
bool ceres_round(const std::vector<PoseCorrespondence>& c, const std::vector<bool>& inlier, const PinholeCamera& K,
                 const OdometryPrior* prior, const InformationPrior* depth, const RefineOptions& options,
                 PoseParams* pose_params) {
  std::vector<Eigen::Vector3d> points(c.size());
  for (size_t i = 0; i < c.size(); ++i) points[i] = c[i].p_world;
  double* pose = pose_params->data();
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddParameterBlock(pose, 6);
  int residuals = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (!inlier[i]) continue;
    const bool d = options.use_depth && c[i].depth > 0.0;
    if (d) {
      problem.AddResidualBlock(
          ReprojectionDepthCost::create(K, c[i].uv.x(), c[i].uv.y(), c[i].depth, c[i].sigma_px,
                                        options.depth_noise.sigma(c[i].depth)),
          new ceres::HuberLoss(std::sqrt(options.chi2_3dof)), pose, points[i].data());
    } else {
      problem.AddResidualBlock(ReprojectionCost::create(K, c[i].uv.x(), c[i].uv.y(), c[i].sigma_px),
                               new ceres::HuberLoss(std::sqrt(options.chi2_2dof)), pose, points[i].data());
    }
    problem.SetParameterBlockConstant(points[i].data());
    ++residuals;
  }
  if (prior) problem.AddResidualBlock(PosePriorCost::create(prior->T_world_camera, prior->covariance), nullptr, pose);
  if (depth)
    problem.AddResidualBlock(PosePriorCost::create_from_information(depth->T_world_camera, depth->information),
                             nullptr, pose);
  if (residuals == 0 && !prior && !depth) return false;
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  return true;
}
}  // namespace

RefineResult refine_pose(const std::vector<PoseCorrespondence>& c, const PinholeCamera& K,
                         const Isometry3& T_initial, const OdometryPrior* prior, const RefineOptions& options,
                         const InformationPrior* depth) {
  RefineResult out;
  out.T_world_camera = T_initial;
  out.inlier.assign(c.size(), true);
  PoseParams pose = pose_to_params(T_initial);
  const bool lm = options.solver == PoseSolver::kLevenbergMarquardt;
  Isometry3 T_lm = T_initial;  // the LM path's pose (no angle-axis round trip between rounds)
  for (int round = 0; round < options.rounds; ++round) {
    if (lm) {
      const bool any = std::find(out.inlier.begin(), out.inlier.end(), true) != out.inlier.end();
      if (!any && !prior && !depth) break;
      T_lm = minimise_pose_lm(c, out.inlier, K, T_lm, prior, depth, options);
      pose = pose_to_params(T_lm);
      if (!pose.allFinite()) {
        pose = pose_to_params(T_initial);
        T_lm = T_initial;
        break;
      }
    } else {
      if (!ceres_round(c, out.inlier, K, prior, depth, options, &pose)) break;
      if (!pose.allFinite()) {
        pose = pose_to_params(T_initial);
        break;
      }
    }
    // Reclassify every correspondence (an outlier may come back) at the new pose.
    for (size_t i = 0; i < c.size(); ++i) {
      const bool d = options.use_depth && c[i].depth > 0.0;
      const double e = chi2(c[i], K, pose, d, options.depth_noise);
      out.inlier[i] = e >= 0.0 && e <= (d ? options.chi2_3dof : options.chi2_2dof);
    }
  }
  out.T_world_camera = lm ? T_lm : params_to_pose(pose);
  out.inliers = 0;
  for (bool b : out.inlier) out.inliers += b ? 1 : 0;
  return out;
}

}  // namespace activemap::slam::tracking
