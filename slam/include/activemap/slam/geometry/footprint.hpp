#pragma once
// Top-view footprints of objects standing on the desk (world x-y plane, metres):
// rotated rectangles and discs, as convex polygons, with the overlap and containment
// tests the scene checker needs and the minimum-area rectangle of a point set.
#include <Eigen/Core>
#include <vector>

namespace activemap::slam {

struct OrientedRect2 {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double yaw = 0.0;                                     // rad
  Eigen::Vector2d half_extent = Eigen::Vector2d::Zero();  // m
};

using Polygon2 = std::vector<Eigen::Vector2d>;  // convex, counter-clockwise

Polygon2 rect_polygon(const OrientedRect2& r);
// Regular polygon with `segments` corners circumscribing the disc (so it covers it).
Polygon2 disc_polygon(const Eigen::Vector2d& centre, double radius, int segments = 48);

// Separating-axis test on two convex polygons; touching counts as no overlap when the
// penetration depth is below `tolerance` (m).
bool convex_polygons_overlap(const Polygon2& a, const Polygon2& b, double tolerance = 1e-6);

// True when every vertex of `inner` lies inside the axis-aligned rectangle.
bool polygon_inside_box(const Polygon2& inner, const Eigen::Vector2d& min_corner,
                        const Eigen::Vector2d& max_corner, double tolerance = 1e-9);

// Convex hull (Andrew's monotone chain), counter-clockwise, no collinear points.
Polygon2 convex_hull(std::vector<Eigen::Vector2d> points);

// Minimum-area enclosing rectangle by rotating calipers over the convex hull.
// yaw is wrapped to [-pi/4, pi/4) with half_extent swapped accordingly.
OrientedRect2 min_area_rect(const std::vector<Eigen::Vector2d>& points);

}  // namespace activemap::slam
