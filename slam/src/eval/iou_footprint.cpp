#include "activemap/slam/eval/iou_footprint.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace activemap::slam::eval {

double polygon_area(const Polygon2& p) {
  double a2 = 0.0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % n];
    a2 += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(a2) * 0.5;
}

namespace {
double signed_area2(const Polygon2& p) {
  double a2 = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    a2 += a.x() * b.y() - a.y() * b.x();
  }
  return a2;
}
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

Polygon2 convex_polygon_intersection(const Polygon2& subject, const Polygon2& clip_poly) {
  if (subject.size() < 3 || clip_poly.size() < 3) return {};
  // Clip edges with the interior on the left (counter-clockwise).
  Polygon2 clipper = clip_poly;
  if (signed_area2(clipper) < 0.0) std::reverse(clipper.begin(), clipper.end());
  Polygon2 out = subject;
  const size_t m = clipper.size();
  for (size_t k = 0; k < m && !out.empty(); ++k) {
    const Eigen::Vector2d& e0 = clipper[k];
    const Eigen::Vector2d e = clipper[(k + 1) % m] - e0;
    if (e.norm() < 1e-15) continue;
    Polygon2 in = std::move(out);
    out.clear();
    const size_t n = in.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = in[i];
      const Eigen::Vector2d& b = in[(i + 1) % n];
      const double da = cross2(e, a - e0), db = cross2(e, b - e0);  // >= 0: inside
      if (da >= 0.0) out.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + da / (da - db) * (b - a));
    }
    if (out.size() < 3) out.clear();
  }
  return out;
}

double disc_intersection_area(const Eigen::Vector2d& c1, double r1, const Eigen::Vector2d& c2,
                              double r2) {
  if (!(r1 > 0.0) || !(r2 > 0.0)) return 0.0;
  const double d = (c1 - c2).norm();
  if (d >= r1 + r2) return 0.0;
  if (d <= std::abs(r1 - r2)) {
    const double r = std::min(r1, r2);
    return std::numbers::pi * r * r;
  }
  const double a1 = std::acos(std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0));
  const double a2 = std::acos(std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0));
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * a1 + r2 * r2 * a2 - 0.5 * std::sqrt(std::max(0.0, k));
}

Polygon2 area_preserving_disc_polygon(const Eigen::Vector2d& centre, double radius, int corners) {
  corners = std::max(corners, 3);
  // Area of a regular n-gon with circumradius R: n/2 R^2 sin(2 pi / n) = pi r^2.
  const double R = radius * std::sqrt(2.0 * std::numbers::pi /
                                      (corners * std::sin(2.0 * std::numbers::pi / corners)));
  Polygon2 p;
  p.reserve(corners);
  for (int i = 0; i < corners; ++i) {
    const double a = 2.0 * std::numbers::pi * i / corners;
    p.emplace_back(centre + R * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

Polygon2 cuboid_footprint(const ObjectSolid& s) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1 ? 1 : -1) * s.half_extents.x(),
                                (i & 2 ? 1 : -1) * s.half_extents.y(),
                                (i & 4 ? 1 : -1) * s.half_extents.z());
    pts.push_back((s.centre + s.R_world_object * local).head<2>());
  }
  return convex_hull(std::move(pts));
}

double iou_2d(const ObjectSolid& a, const ObjectSolid& b) {
  if (!a.valid() || !b.valid()) return std::nan("");
  const Eigen::Vector2d ca = a.centre.head<2>(), cb = b.centre.head<2>();
  double inter = 0.0, area_a = 0.0, area_b = 0.0;
  if (a.is_cylinder() && b.is_cylinder()) {
    inter = disc_intersection_area(ca, a.radius(), cb, b.radius());
    area_a = std::numbers::pi * a.radius() * a.radius();
    area_b = std::numbers::pi * b.radius() * b.radius();
  } else {
    const Polygon2 pa =
        a.is_cylinder() ? area_preserving_disc_polygon(ca, a.radius()) : cuboid_footprint(a);
    const Polygon2 pb =
        b.is_cylinder() ? area_preserving_disc_polygon(cb, b.radius()) : cuboid_footprint(b);
    area_a = polygon_area(pa);
    area_b = polygon_area(pb);
    inter = polygon_area(convex_polygon_intersection(pa, pb));
  }
  const double uni = area_a + area_b - inter;
  if (!(uni > 0.0)) return 0.0;
  return std::clamp(inter / uni, 0.0, 1.0);
}

}  // namespace activemap::slam::eval
