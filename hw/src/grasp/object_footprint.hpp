#pragma once
// A map object seen from above, for grasp candidates and their clearance: its vertical
// axis (the object axis closest to world z), the two horizontal axes with their half
// extents, the top height; footprints (rotated rectangles, discs) and distances to them.
#include <Eigen/Core>
#include <vector>

#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

struct UprightSolid {
  Eigen::Vector2d horizontal_axis[2];  // unit, world x-y (a cylinder: world x and y)
  double horizontal_half[2] = {0, 0};  // half extents along them, m
  double half_height = 0.0;            // along the vertical axis, m
  double top_z = 0.0;                  // highest point of the solid (world), m
};
UprightSolid upright_solid(const slam::MapObject& o);

struct FootprintShape {
  bool disc = false;
  Eigen::Vector2d centre{0, 0};
  Eigen::Vector2d axis[2];             // rectangle axes (unit)
  double half[2] = {0, 0};             // rectangle half extents; disc: half[0] = radius
};
FootprintShape footprint_of(const slam::MapObject& o);
// Distance from a point to the footprint (0 inside), m.
double distance_to_footprint(const Eigen::Vector2d& p, const FootprintShape& f);
// The open finger pads at T_world_ee (their footprint corners and centres) to the
// nearest neighbour footprint, m; 1 m when there is none.
double finger_clearance(const slam::Isometry3& T_world_ee, const GripperGeometry& g,
                        const std::vector<FootprintShape>& neighbours);

}  // namespace activemap::hw::grasp
