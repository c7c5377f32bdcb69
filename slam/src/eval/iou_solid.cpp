#include "activemap/slam/eval/iou_solid.hpp"

#include <algorithm>
#include <cmath>

#include "activemap/slam/eval/convex_polyhedron.hpp"
#include "activemap/slam/eval/iou_footprint.hpp"

namespace activemap::slam::eval {

namespace {
double height_overlap(const ObjectSolid& a, const ObjectSolid& b) {
  const double lo = std::max(a.centre.z() - a.half_extents.z(), b.centre.z() - b.half_extents.z());
  const double hi = std::min(a.centre.z() + a.half_extents.z(), b.centre.z() + b.half_extents.z());
  return std::max(0.0, hi - lo);
}

// The upright cylinder as a prism over the area-preserving polygon of its disc.
Polygon2 cylinder_base(const ObjectSolid& c) {
  return area_preserving_disc_polygon(c.centre.head<2>(), c.radius());
}
}  // namespace

double intersection_volume(const ObjectSolid& a, const ObjectSolid& b) {
  if (!a.valid() || !b.valid()) return std::nan("");
  if (a.is_cylinder() && b.is_cylinder()) {
    const double h = height_overlap(a, b);
    if (h <= 0.0) return 0.0;
    return h *
           disc_intersection_area(a.centre.head<2>(), a.radius(), b.centre.head<2>(), b.radius());
  }
  // Quick reject on bounding spheres.
  if ((a.centre - b.centre).norm() > a.half_extents.norm() + b.half_extents.norm()) return 0.0;
  if (!a.is_cylinder() && !b.is_cylinder()) {
    const ConvexPolyhedron pa = box_polyhedron(a.centre, a.R_world_object, a.half_extents);
    return volume(clip(pa, box_half_spaces(b.centre, b.R_world_object, b.half_extents)));
  }
  const ObjectSolid& box = a.is_cylinder() ? b : a;
  const ObjectSolid& cyl = a.is_cylinder() ? a : b;
  const ConvexPolyhedron pbox = box_polyhedron(box.centre, box.R_world_object, box.half_extents);
  const double z0 = cyl.centre.z() - cyl.half_extents.z(),
               z1 = cyl.centre.z() + cyl.half_extents.z();
  return volume(clip(pbox, prism_half_spaces(cylinder_base(cyl), z0, z1)));
}

double iou_3d(const ObjectSolid& a, const ObjectSolid& b) {
  const double inter = intersection_volume(a, b);
  if (std::isnan(inter)) return inter;
  const double uni = a.volume() + b.volume() - inter;
  if (!(uni > 0.0)) return 0.0;
  return std::clamp(inter / uni, 0.0, 1.0);
}

}  // namespace activemap::slam::eval
