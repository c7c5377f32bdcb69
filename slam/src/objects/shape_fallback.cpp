#include <cmath>
#include <limits>
#include <numbers>

#include "activemap/slam/geometry/footprint.hpp"
#include "activemap/slam/objects/circle_fit.hpp"
#include "activemap/slam/objects/shape_table.hpp"
#include "activemap/slam/objects/top_view_outline.hpp"
#include "activemap/slam/objects/tight_box.hpp"

namespace activemap::slam::objects {

namespace {
constexpr double kClearFitRatio = 0.5;  // the rectangle fits at least twice as well ...
constexpr double kMinAspect = 1.3;      // ... and is clearly longer than wide

// Distance of p to the boundary of the rectangle (centre, yaw, half extents).
double distance_to_rect_boundary(const Eigen::Vector2d& p, const OrientedRect2& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const Eigen::Vector2d d = p - r.centre;
  const Eigen::Vector2d q(std::abs(c * d.x() + s * d.y()), std::abs(-s * d.x() + c * d.y()));
  const Eigen::Vector2d out = (q - r.half_extent).cwiseMax(0.0);
  if (out.squaredNorm() > 0.0) return out.norm();
  return std::min(r.half_extent.x() - q.x(), r.half_extent.y() - q.y());
}
}  // namespace

ShapeFitChoice choose_shape_by_fit(const std::vector<Eigen::Vector3d>& points_world,
                                   const Eigen::Vector3d& table_normal) {
  ShapeFitChoice choice;
  const Eigen::Matrix3d R_t = table_aligned_rotation(table_normal, 0.0);
  std::vector<Eigen::Vector2d> top;
  for (const auto& p : points_world)
    if (p.allFinite()) top.push_back((R_t.transpose() * p).head<2>());
  if (top.size() < 10) return choice;
  const std::vector<Eigen::Vector2d> outline = top_view_outline(top);
  const CircleFit circle = fit_circle(outline);
  // The rectangles' bounds over the points are those over their convex hull's corners (a
  // subset of the points, the same projections): 30-60 corners, not 8000 points (issue 18).
  const Polygon2 hull = convex_hull(top);
  // Rectangle fit: over yaws in 1-deg steps on [-45, 45), the axis-aligned bounds of the
  // points in that frame, scored by the outline's distance to the rectangle boundary.
  // (The minimum-area rectangle alone is ambiguous for an L of two faces.)
  double best_rect = std::numeric_limits<double>::infinity();
  double best_aspect = 1.0;
  for (int k = 0; k < 90; ++k) {
    const double yaw = (-45.0 + k) * std::numbers::pi / 180.0;
    const double c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                    hi = -lo;
    for (const auto& p : hull) {
      const Eigen::Vector2d q(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    OrientedRect2 rect;
    rect.yaw = yaw;
    const Eigen::Vector2d mid = 0.5 * (lo + hi);
    rect.centre = Eigen::Vector2d(c * mid.x() - s * mid.y(), s * mid.x() + c * mid.y());
    rect.half_extent = 0.5 * (hi - lo);
    double sum = 0.0;
    for (const auto& p : outline) {
      const double d = distance_to_rect_boundary(p, rect);
      sum += d * d;
    }
    const double rms = std::sqrt(sum / static_cast<double>(outline.size()));
    if (rms < best_rect) {
      best_rect = rms;
      const double lo_side = rect.half_extent.minCoeff(), hi_side = rect.half_extent.maxCoeff();
      best_aspect = lo_side > 0.0 ? hi_side / lo_side : std::numeric_limits<double>::infinity();
    }
  }
  choice.rect_rms = best_rect;
  choice.rect_aspect = best_aspect;
  choice.circle_rms =
      circle.status == Status::ok ? circle.rms : std::numeric_limits<double>::infinity();
  choice.shape = choice.circle_rms < choice.rect_rms ? ObjectShape::cylinder : ObjectShape::cuboid;
  return choice;
}

ObjectShape resolve_shape(const ShapeTable& table, std::string_view class_name,
                          const std::vector<Eigen::Vector3d>& points_world,
                          const Eigen::Vector3d& table_normal) {
  const ObjectShape s = table.lookup(class_name);
  if (s != ObjectShape::unknown) return s;
  return choose_shape_by_fit(points_world, table_normal).shape;
}

ObjectShape resolve_shape_with_evidence(const ShapeTable& table, std::string_view class_name,
                                        const std::vector<Eigen::Vector3d>& points_world,
                                        const Eigen::Vector3d& table_normal, int min_points) {
  const ObjectShape s = table.lookup(class_name);
  if (s != ObjectShape::cylinder) return resolve_shape(table, class_name, points_world, table_normal);
  if (static_cast<int>(points_world.size()) < min_points) return s;
  const ShapeFitChoice c = choose_shape_by_fit(points_world, table_normal);
  if (c.shape == ObjectShape::cuboid && c.rect_rms <= kClearFitRatio * c.circle_rms && c.rect_aspect >= kMinAspect)
    return ObjectShape::cuboid;
  return s;
}

}  // namespace activemap::slam::objects
