#pragma once
// The arm's collision scene as a real robot knows it: the desk plane, the object map's
// solids and the boxes of what the depth camera saw on the desk that the map does not
// explain (slam/map/desk_occupancy.hpp), each grown by a safety margin (on top of
// ArmCollisionOptions::obstacle_margin_m), since the map is an estimate and may still miss
// part of an object, or a whole one.
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/slam/map/desk_occupancy.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::arm {

// desk_height: z of the desk plane (world), m. Objects with an invalid solid are left out.
CollisionScene collision_scene_from_map(const slam::ObjectMap& map, double desk_height, double margin_m,
                                       const std::vector<slam::DeskBox>& unexplained = {});

}  // namespace activemap::hw::arm
