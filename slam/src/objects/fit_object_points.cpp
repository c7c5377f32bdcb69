#include "activemap/slam/objects/fit_object_points.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_set>

#include "activemap/slam/geometry/footprint.hpp"
#include "activemap/slam/objects/circle_fit.hpp"
#include "activemap/slam/objects/initial_pose.hpp"
#include "activemap/slam/objects/isolation_forest.hpp"
#include "activemap/slam/objects/shape_table.hpp"
#include "activemap/slam/objects/slice_refinement.hpp"
#include "activemap/slam/objects/tight_box.hpp"
#include "activemap/slam/objects/top_view_outline.hpp"
#include "activemap/slam/geometry/voxel_key.hpp"

namespace activemap::slam::objects {

namespace {
// One point per voxel, the first in input order (deterministic).
std::vector<Eigen::Vector3d> voxel_grid(const std::vector<Eigen::Vector3d>& pts, double cell) {
  if (!(cell > 0.0)) return pts;
  std::unordered_set<VoxelKey, VoxelKeyHash> seen;
  std::vector<Eigen::Vector3d> out;
  const double inv = 1.0 / cell;
  for (const auto& p : pts) {
    if (seen.insert(VoxelKey::of(p, inv)).second) out.push_back(p);
  }
  return out;
}

TablePlane unit_plane(const TablePlane& t) {
  TablePlane u = t;
  const double n = t.normal.norm();
  if (n > 0.0 && std::isfinite(n)) {
    u.normal = t.normal / n;
    u.d = t.d / n;
  }
  return u;
}

// A table-aligned box extended down to the table plane; false when it lies below it.
bool extend_to_table(OrientedBox& b, const TablePlane& table) {
  const Eigen::Vector3d up = b.R_world_object.col(2);
  const double hc = table.height_at(b.centre);
  const double top = hc + b.half_extents.z();
  if (!(top > 0.0)) return false;
  const double half = 0.5 * top;
  b.centre += (half - hc) * up / std::max(1e-9, up.dot(table.normal));
  b.half_extents.z() = half;
  return true;
}
}  // namespace

std::optional<OrientedBox> tight_upright_box_to_table(const std::vector<Eigen::Vector3d>& points_world,
                                                      const TablePlane& table_in) {
  const TablePlane table = unit_plane(table_in);
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : points_world)
    if (p.allFinite()) pts.push_back(p);
  if (pts.size() < 3 || !table.normal.allFinite() || !std::isfinite(table.d)) return std::nullopt;
  const auto yaw = min_area_rect_yaw(pts, table.normal);
  if (!yaw) return std::nullopt;
  const Eigen::Matrix3d R = table_aligned_rotation(table.normal, *yaw);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& p : pts) {
    const Eigen::Vector3d q = R.transpose() * p;
    lo = lo.cwiseMin(q.head<2>());
    hi = hi.cwiseMax(q.head<2>());
    top = std::max(top, table.height_at(p));
  }
  if (!(top > 0.0) || !((hi - lo).minCoeff() > 0.0)) return std::nullopt;
  OrientedBox b;
  b.R_world_object = R;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  // Local z of a point is normal . p = height - d: the box spans heights [0, top].
  b.centre = R * Eigen::Vector3d(mid.x(), mid.y(), 0.5 * top - table.d);
  b.half_extents = Eigen::Vector3d(0.5 * (hi.x() - lo.x()), 0.5 * (hi.y() - lo.y()), 0.5 * top);
  return b;
}

FitObjectPointsResult fit_object_points(const std::vector<Eigen::Vector3d>& points_world, const TablePlane& table_in,
                                        const FitObjectPointsOptions& options) {
  FitObjectPointsResult r;
  auto fail = [&](Status s, std::string why) {
    r.status = s;
    r.why = std::move(why);
    return r;
  };
  const TablePlane table = unit_plane(table_in);
  if (!table.normal.allFinite() || !std::isfinite(table.d) || table.normal.norm() < 0.5)
    return fail(Status::non_finite_input, "bad table plane");
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(points_world.size());
  for (const auto& p : points_world) {
    if (!p.allFinite()) continue;
    ++r.points_in;
    if (table.height_at(p) >= options.min_height_m) pts.push_back(p);
  }
  if (r.points_in == 0) return fail(Status::too_few_points, "no finite point");
  pts = voxel_grid(pts, options.voxel_m);
  if (options.isolation_forest && pts.size() >= 30) {
    IsolationForestOptions io;
    io.seed = options.seed;
    pts = remove_isolation_outliers(pts, io);
  }
  r.points_used = static_cast<int>(pts.size());
  if (r.points_used < std::max(options.min_points, 4))
    return fail(Status::too_few_points, std::to_string(r.points_used) + " points above the table after filtering");

  const ShapeFitChoice choice = choose_shape_by_fit(pts, table.normal);
  r.chosen = choice.shape;
  r.circle_rms = choice.circle_rms;
  r.rect_rms = choice.rect_rms;
  r.shape = options.shape != ObjectShape::unknown ? options.shape : choice.shape;
  if (r.shape == ObjectShape::unknown) r.shape = ObjectShape::cuboid;

  const Eigen::Hyperplane<double, 3> plane(table.normal, table.d);
  if (r.shape == ObjectShape::cylinder) {
    const Eigen::Matrix3d R0 = table_aligned_rotation(table.normal, 0.0);
    std::vector<Eigen::Vector2d> top;
    double top_h = -std::numeric_limits<double>::infinity();
    for (const auto& p : pts) {
      top.push_back((R0.transpose() * p).head<2>());
      top_h = std::max(top_h, table.height_at(p));
    }
    // The circle of the top-view outline (the farthest point per 5-deg sector about the
    // centroid, as the shape choice uses): a single view sees the front of the side and the
    // top cap, whose interior points would pull a fit on every point inwards (a filled disc
    // fits a circle of radius r / sqrt 2).
    const CircleFit c = fit_circle(top_view_outline(top));
    // The footprint's half diagonal bounds a sensible radius (a flat arc fits a huge circle).
    const double half_diag = min_area_rect(top).half_extent.norm();
    if (c.status == Status::ok && c.radius > 0.0 && std::isfinite(c.radius) && top_h > 0.0 &&
        c.radius <= options.max_radius_ratio * half_diag) {
      r.box.centre = R0 * Eigen::Vector3d(c.centre.x(), c.centre.y(), 0.5 * top_h - table.d);
      r.box.R_world_object = R0;
      r.box.half_extents = {c.radius, c.radius, 0.5 * top_h};
      r.circle_rms = c.rms;
      return r;
    }
    if (options.shape == ObjectShape::cylinder) return fail(Status::degenerate, "cylinder fit failed");
    r.shape = ObjectShape::cuboid;  // fall back
  }
  const InitialCuboid init = initial_cuboid(pts, table.normal, {});
  if (init.status != Status::ok) return fail(init.status, std::string("initial cuboid: ") + to_string(init.status));
  OrientedBox b = init.box;
  if (!extend_to_table(b, table)) return fail(Status::degenerate, "the box lies below the table");
  if (options.slice_refinement) {
    std::vector<Eigen::Vector3d> local;
    local.reserve(pts.size());
    for (const auto& p : pts) local.push_back(b.R_world_object.transpose() * (p - b.centre));
    const SliceRefinementResult s = refine_by_slice_sparsity(local, b.half_extents);
    if (s.status == Status::ok && s.half_extents.minCoeff() > 0.0) {
      b.centre += b.R_world_object * s.centre;
      b.half_extents = s.half_extents;
    }
  }
  if (!(b.half_extents.minCoeff() > 0.0) || !b.centre.allFinite()) return fail(Status::degenerate, "empty box");
  r.box = b;
  return r;
}

}  // namespace activemap::slam::objects
