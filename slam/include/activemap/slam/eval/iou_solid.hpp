#pragma once
// Exact 3D IoU of the object solids (SPEC 6).
//   cuboid / cuboid:     general 9-DoF boxes, convex polyhedron clipping (exact);
//   cylinder / cylinder: upright cylinders, lens area x height overlap (exact);
//   cuboid / cylinder:   the cylinder as an upright prism over the area-preserving
//                        64-gon of its disc (same volume), then polyhedron clipping
//                        (relative IoU error below ~0.2 %).
#include "activemap/slam/eval/object_solid.hpp"

namespace activemap::slam::eval {

// Volume of the intersection (m^3); NaN for an invalid solid.
double intersection_volume(const ObjectSolid& a, const ObjectSolid& b);
// Intersection over union in [0, 1]; NaN for an invalid solid.
double iou_3d(const ObjectSolid& a, const ObjectSolid& b);

}  // namespace activemap::slam::eval
