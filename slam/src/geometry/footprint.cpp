#include "activemap/slam/geometry/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace activemap::slam {

Polygon2 rect_polygon(const OrientedRect2& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const Eigen::Vector2d ax(c, s), ay(-s, c);
  const Eigen::Vector2d hx = r.half_extent.x() * ax, hy = r.half_extent.y() * ay;
  return {r.centre - hx - hy, r.centre + hx - hy, r.centre + hx + hy, r.centre - hx + hy};
}

Polygon2 disc_polygon(const Eigen::Vector2d& centre, double radius, int segments) {
  Polygon2 p;
  p.reserve(segments);
  const double r = radius / std::cos(std::numbers::pi / segments);  // circumscribed
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    p.emplace_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

namespace {
// Overlap depth of the projections of a and b on `axis` (negative when separated).
double projection_overlap(const Polygon2& a, const Polygon2& b, const Eigen::Vector2d& axis) {
  double amin = std::numeric_limits<double>::max(), amax = -amin;
  double bmin = amin, bmax = -amin;
  for (const auto& p : a) {
    const double d = p.dot(axis);
    amin = std::min(amin, d);
    amax = std::max(amax, d);
  }
  for (const auto& p : b) {
    const double d = p.dot(axis);
    bmin = std::min(bmin, d);
    bmax = std::max(bmax, d);
  }
  return std::min(amax, bmax) - std::max(amin, bmin);
}
}  // namespace

bool convex_polygons_overlap(const Polygon2& a, const Polygon2& b, double tolerance) {
  for (const Polygon2* poly : {&a, &b}) {
    const size_t n = poly->size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % n] - (*poly)[i];
      if (e.norm() < 1e-15) continue;
      const Eigen::Vector2d axis = Eigen::Vector2d(-e.y(), e.x()).normalized();
      if (projection_overlap(a, b, axis) <= tolerance) return false;
    }
  }
  return true;
}

bool polygon_inside_box(const Polygon2& inner, const Eigen::Vector2d& min_corner,
                        const Eigen::Vector2d& max_corner, double tolerance) {
  for (const auto& p : inner) {
    if (p.x() < min_corner.x() - tolerance || p.y() < min_corner.y() - tolerance ||
        p.x() > max_corner.x() + tolerance || p.y() > max_corner.y() + tolerance)
      return false;
  }
  return true;
}

Polygon2 convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  Polygon2 hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

OrientedRect2 min_area_rect(const std::vector<Eigen::Vector2d>& points) {
  OrientedRect2 best;
  const Polygon2 hull = convex_hull(points);
  if (hull.empty()) return best;
  if (hull.size() < 3) {
    const Eigen::Vector2d a = hull.front(), b = hull.back();
    best.centre = 0.5 * (a + b);
    const Eigen::Vector2d d = b - a;
    best.yaw = std::atan2(d.y(), d.x());
    best.half_extent = {0.5 * d.norm(), 0.0};
  } else {
    double best_area = std::numeric_limits<double>::max();
    const size_t n = hull.size();
    for (size_t i = 0; i < n; ++i) {  // the optimum has a side on a hull edge
      const Eigen::Vector2d e = (hull[(i + 1) % n] - hull[i]).normalized();
      const Eigen::Vector2d f(-e.y(), e.x());
      double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
      for (const auto& p : hull) {
        umin = std::min(umin, p.dot(e));
        umax = std::max(umax, p.dot(e));
        vmin = std::min(vmin, p.dot(f));
        vmax = std::max(vmax, p.dot(f));
      }
      const double area = (umax - umin) * (vmax - vmin);
      if (area < best_area - 1e-15) {
        best_area = area;
        best.yaw = std::atan2(e.y(), e.x());
        best.centre = 0.5 * (umin + umax) * e + 0.5 * (vmin + vmax) * f;
        best.half_extent = {0.5 * (umax - umin), 0.5 * (vmax - vmin)};
      }
    }
  }
  // Canonical yaw in [-pi/4, pi/4): a rectangle repeats every 90 degrees.
  constexpr double kQuarter = std::numbers::pi / 2.0;
  while (best.yaw >= kQuarter / 2.0) {
    best.yaw -= kQuarter;
    best.half_extent = {best.half_extent.y(), best.half_extent.x()};
  }
  while (best.yaw < -kQuarter / 2.0) {
    best.yaw += kQuarter;
    best.half_extent = {best.half_extent.y(), best.half_extent.x()};
  }
  return best;
}

}  // namespace activemap::slam
