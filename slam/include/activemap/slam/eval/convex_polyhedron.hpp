#pragma once
// Convex polyhedra as face lists, half-space clipping and volume: the machinery of the
// exact 3D IoU of oriented cuboids (SPEC 6). Metres.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/footprint.hpp"

namespace activemap::slam::eval {

// Each face is a planar convex polygon (its vertices in cyclic order, either winding).
struct ConvexPolyhedron {
  std::vector<std::vector<Eigen::Vector3d>> faces;
  bool empty() const { return faces.empty(); }
};

// Points x with normal.dot(x) <= offset.
struct HalfSpace {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

// Box with centre, rotation R_world_box (columns = box axes) and half extents.
ConvexPolyhedron box_polyhedron(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R_world_box,
                                const Eigen::Vector3d& half_extents);
std::vector<HalfSpace> box_half_spaces(const Eigen::Vector3d& centre,
                                       const Eigen::Matrix3d& R_world_box,
                                       const Eigen::Vector3d& half_extents);
// Upright prism over a convex polygon (world x-y) between heights z0 < z1.
ConvexPolyhedron prism_polyhedron(const Polygon2& base, double z0, double z1);
std::vector<HalfSpace> prism_half_spaces(const Polygon2& base_ccw, double z0, double z1);

// The part of `poly` inside the half-space (Sutherland-Hodgman on each face, plus the
// cap polygon on the cutting plane). Empty when nothing is left.
ConvexPolyhedron clip(const ConvexPolyhedron& poly, const HalfSpace& h);
ConvexPolyhedron clip(ConvexPolyhedron poly, const std::vector<HalfSpace>& hs);

// Volume (m^3): fan tetrahedra from the vertex centroid (valid for convex polyhedra).
double volume(const ConvexPolyhedron& poly);

}  // namespace activemap::slam::eval
