#pragma once
// The arm's collision scene as a real robot knows it: the desk plane and the object map's
// solids, each grown by a safety margin (on top of ArmCollisionOptions::obstacle_margin_m),
// since the map is an estimate and may still miss part of an object.
#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::arm {

// desk_height: z of the desk plane (world), m. Objects with an invalid solid are left out.
CollisionScene collision_scene_from_map(const slam::ObjectMap& map, double desk_height, double margin_m);

}  // namespace activemap::hw::arm
