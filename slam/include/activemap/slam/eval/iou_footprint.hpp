#pragma once
// Top-view (world x-y) footprints and their 2D IoU (SPEC 6). Metres.
#include <Eigen/Core>

#include "activemap/slam/eval/object_solid.hpp"
#include "activemap/slam/geometry/footprint.hpp"

namespace activemap::slam::eval {

// Discs are polygonised with this many corners (regular polygon with the disc's area)
// where an exact formula is not used (disc vs polygon, cylinder vs cuboid).
inline constexpr int kDiscPolygonCorners = 64;

// Area of a simple polygon (shoelace, absolute value), m^2.
double polygon_area(const Polygon2& p);
// Intersection of two convex polygons (Sutherland-Hodgman; the clip polygon `b` must be
// convex, either winding). Empty when they do not overlap.
Polygon2 convex_polygon_intersection(const Polygon2& a, const Polygon2& b);
// Area of the intersection of two discs (the lens), exact.
double disc_intersection_area(const Eigen::Vector2d& c1, double r1, const Eigen::Vector2d& c2,
                              double r2);
// Regular polygon with `corners` vertices and the same area as the disc.
Polygon2 area_preserving_disc_polygon(const Eigen::Vector2d& centre, double radius,
                                      int corners = kDiscPolygonCorners);

// Footprint of a cuboid: convex hull of its 8 corners projected on x-y (a rotated
// rectangle when upright). Counter-clockwise.
Polygon2 cuboid_footprint(const ObjectSolid& s);

// Top-view IoU in [0, 1]: rectangles (any convex footprint) by polygon clipping, discs by
// the lens area, rectangle vs disc with the disc polygonised. NaN for an invalid solid.
double iou_2d(const ObjectSolid& a, const ObjectSolid& b);

}  // namespace activemap::slam::eval
