#include "activemap/slam/objects/optimise_object.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <random>

#include "activemap/slam/objects/cost_centre_projection.hpp"
#include "activemap/slam/objects/cost_points_inside.hpp"
#include "activemap/slam/objects/cost_table_normal.hpp"
#include "activemap/slam/objects/cost_tightness.hpp"
#include "activemap/slam/objects/cost_yaw_line.hpp"
#include "activemap/slam/objects/object_parameters.hpp"

namespace activemap::slam::objects {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

bool finite_box(const OrientedBox& b) {
  return b.centre.allFinite() && b.R_world_object.allFinite() && b.half_extents.allFinite() &&
         (b.half_extents.array() > 0.0).all();
}
}  // namespace

OptimiseObjectResult optimise_object(const OrientedBox& initial,
                                     const std::vector<ObjectObservation>& observations,
                                     const std::vector<Eigen::Vector3d>& points_world,
                                     const std::vector<double>& line_yaws_world,
                                     const std::optional<Eigen::Vector3d>& table_normal,
                                     const OptimiseObjectOptions& o) {
  OptimiseObjectResult out;
  out.box = initial;
  if (!finite_box(initial)) {
    const bool finite = initial.centre.allFinite() && initial.R_world_object.allFinite() &&
                        initial.half_extents.allFinite();
    out.status = finite ? Status::degenerate : Status::non_finite_input;
    return out;
  }
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : points_world)
    if (p.allFinite()) pts.push_back(p);
  std::vector<const ObjectObservation*> obs;
  for (const auto& ob : observations)
    if (ob.detection.valid() && ob.T_world_camera.matrix().allFinite()) obs.push_back(&ob);
  if (obs.empty() && pts.empty()) {
    out.status = Status::too_few_points;
    return out;
  }
  // Seeded subsample of the points.
  if (static_cast<int>(pts.size()) > o.max_points && o.max_points > 0) {
    std::mt19937_64 rng(o.seed);
    for (int i = 0; i < o.max_points; ++i) {
      std::uniform_int_distribution<size_t> pick(i, pts.size() - 1);
      std::swap(pts[i], pts[pick(rng)]);
    }
    pts.resize(o.max_points);
  }

  ObjectParameters x = object_parameters_from_box(initial);
  ceres::Problem problem;
  for (const ObjectObservation* ob : obs) {
    if (!ob->any_occluded())
      problem.AddResidualBlock(
          CentreProjectionCost::create(ob->T_world_camera, ob->camera, ob->detection.centre(),
                                       o.centre_sigma_px),
          new ceres::HuberLoss(o.centre_huber_px / o.centre_sigma_px), x.data());
    if (o.use_tightness)
      problem.AddResidualBlock(TightnessCost::create(ob->T_world_camera, ob->camera, ob->detection,
                                                     o.tightness_sigma_px, o.tightness_border_px, ob->occluded),
                               nullptr, x.data());
  }
  const auto rotation = std::make_shared<PointInsideAnalyticCost::RotationCache>();
  for (const auto& p : pts)
    problem.AddResidualBlock(new PointInsideAnalyticCost(p, o.point_sigma_m, rotation),
                             new ceres::CauchyLoss(o.point_cauchy_m / o.point_sigma_m), x.data());
  for (double yaw : line_yaws_world)
    if (std::isfinite(yaw))
      problem.AddResidualBlock(YawLineCost::create(yaw, o.yaw_sigma_deg * kDeg),
                               new ceres::HuberLoss(o.yaw_huber_deg / o.yaw_sigma_deg), x.data());
  if (table_normal && table_normal->allFinite() && table_normal->norm() > 1e-12)
    problem.AddResidualBlock(TableNormalCost::create(*table_normal, o.normal_sigma_deg * kDeg),
                             nullptr, x.data());

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.converged = summary.termination_type == ceres::CONVERGENCE;
  out.message = summary.BriefReport();
  const OrientedBox result = box_from_object_parameters(x);
  if (!summary.IsSolutionUsable() || !finite_box(result)) {
    out.status = Status::degenerate;
    return out;
  }
  out.box = result;
  return out;
}

}  // namespace activemap::slam::objects
