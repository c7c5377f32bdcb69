#include "activemap/slam/tracking/local_bundle_adjustment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

namespace activemap::slam::tracking {

namespace {
double observation_chi2(const Observation& o, const PinholeCamera& K, const PoseParams& pose,
                        const Eigen::Vector3d& X, const DepthNoise& dn, double sigma_px) {
  double X_c[3];
  world_to_camera(pose.data(), X.data(), X_c);
  if (X_c[2] <= 1e-6) return 1e9;
  const double du = (K.fx * X_c[0] / X_c[2] + K.cx - o.uv.x()) / sigma_px;
  const double dv = (K.fy * X_c[1] / X_c[2] + K.cy - o.uv.y()) / sigma_px;
  double e = du * du + dv * dv;
  if (o.depth > 0.0) {
    const double dz = (X_c[2] - o.depth) / dn.sigma(o.depth);
    e += dz * dz;
  }
  return e;
}

double octave_sigma(const Keyframe& kf, int keypoint) {
  return std::pow(1.2, kf.features.keypoints[static_cast<size_t>(keypoint)].octave);
}
}  // namespace

LocalBaReport run_local_ba(LocalMap& map, const LocalBaOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalBaReport rep;
  auto& kfs = map.keyframes();
  if (kfs.size() < 2) return rep;
  const std::vector<size_t> window = map.window(options.window);
  const std::vector<uint64_t> point_ids = map.points_seen_by(window);
  const std::set<uint64_t> point_set(point_ids.begin(), point_ids.end());
  const std::set<size_t> window_set(window.begin(), window.end());

  // Keyframes taking part: the window (free) and every other keyframe seeing the points (fixed).
  std::map<size_t, PoseParams> poses;
  std::set<size_t> fixed;
  for (size_t k = 0; k < kfs.size(); ++k) {
    bool involved = window_set.count(k) > 0;
    if (!involved)
      for (const auto& o : kfs[k].observations)
        if (point_set.count(o.point_id)) {
          involved = true;
          break;
        }
    if (!involved) continue;
    poses[k] = pose_to_params(kfs[k].T_world_camera);
    if (!window_set.count(k)) fixed.insert(k);
  }
  // The keyframe a window keyframe was depth-aligned to takes part (fixed when outside).
  if (options.use_depth_links)
    for (size_t k : window) {
      const auto& link = kfs[k].depth_link;
      if (link && link->reference < kfs.size() && !poses.count(link->reference)) {
        poses[link->reference] = pose_to_params(kfs[link->reference].T_world_camera);
        fixed.insert(link->reference);
      }
    }
  bool has_prior = false;
  if (options.use_priors)
    for (size_t k : window) has_prior = has_prior || kfs[k].prior.has_value();
  if (options.fix_first_keyframe && poses.count(0)) fixed.insert(0);
  if (fixed.empty() && !has_prior) fixed.insert(window.front());

  std::map<uint64_t, Eigen::Vector3d> points;
  for (uint64_t id : point_ids) points[id] = map.points().at(id).p_world;

  ceres::Problem::Options po;
  ceres::Problem problem(po);
  for (auto& [k, p] : poses) problem.AddParameterBlock(p.data(), 6);
  for (auto& [id, X] : points) problem.AddParameterBlock(X.data(), 3);
  for (auto& [k, p] : poses) {
    const Keyframe& kf = kfs[k];
    for (const auto& o : kf.observations) {
      auto it = points.find(o.point_id);
      if (it == points.end()) continue;
      const double s = octave_sigma(kf, o.keypoint);
      if (o.depth > 0.0) {
        problem.AddResidualBlock(ReprojectionDepthCost::create(kf.K, o.uv.x(), o.uv.y(), o.depth, s,
                                                               options.depth_noise.sigma(o.depth)),
                                 new ceres::HuberLoss(std::sqrt(options.chi2_3dof)), p.data(), it->second.data());
      } else {
        problem.AddResidualBlock(ReprojectionCost::create(kf.K, o.uv.x(), o.uv.y(), s),
                                 new ceres::HuberLoss(std::sqrt(options.chi2_2dof)), p.data(), it->second.data());
      }
      ++rep.residuals;
    }
    if (options.use_priors && kf.prior && !fixed.count(k))
      problem.AddResidualBlock(PosePriorCost::create(kf.prior->T_world_camera, kf.prior->covariance), nullptr,
                               p.data());
  }
  // Keyframes placed by the depth alignment keep their measured pose relative to the
  // keyframe they were aligned to (when both take part).
  for (auto& [k, p] : poses) {
    const auto& link = kfs[k].depth_link;
    if (!options.use_depth_links || !link || fixed.count(k)) continue;
    auto ref = poses.find(link->reference);
    if (ref == poses.end()) continue;
    problem.AddResidualBlock(RelativePoseCost::create(link->T_reference_keyframe, link->information), nullptr,
                             ref->second.data(), p.data());
    ++rep.depth_links;
  }
  for (size_t k : fixed) problem.SetParameterBlockConstant(poses[k].data());
  rep.keyframes = static_cast<int>(poses.size());
  rep.fixed_keyframes = static_cast<int>(fixed.size());
  rep.points = static_cast<int>(points.size());
  if (rep.residuals == 0 && rep.depth_links == 0) return rep;

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = options.max_iterations;
  if (options.time_budget_s > 0.0) so.max_solver_time_in_seconds = options.time_budget_s;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  rep.initial_cost = summary.initial_cost;
  rep.final_cost = summary.final_cost;

  // Write back and drop the observations that are still outliers.
  for (auto& [k, p] : poses)
    if (!fixed.count(k) && p.allFinite()) kfs[k].T_world_camera = params_to_pose(p);
  for (auto& [id, X] : points)
    if (X.allFinite()) map.points().at(id).p_world = X;
  std::vector<uint64_t> orphaned;
  for (auto& [k, p] : poses) {
    Keyframe& kf = kfs[k];
    std::vector<Observation> kept;
    for (const auto& o : kf.observations) {
      auto it = points.find(o.point_id);
      if (it != points.end()) {
        const double e = observation_chi2(o, kf.K, p, it->second, options.depth_noise, octave_sigma(kf, o.keypoint));
        if (e > (o.depth > 0.0 ? options.chi2_3dof : options.chi2_2dof)) {
          kf.point_of_keypoint[static_cast<size_t>(o.keypoint)] = -1;
          MapPoint* mp = map.point(o.point_id);
          if (mp && --mp->keyframe_observations <= 0) orphaned.push_back(o.point_id);
          ++rep.outliers_removed;
          continue;
        }
      }
      kept.push_back(o);
    }
    kf.observations = std::move(kept);
  }
  for (uint64_t id : orphaned) map.remove_point(id);
  rep.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

}  // namespace activemap::slam::tracking
