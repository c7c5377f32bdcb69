#pragma once
// The static Bullet shape of a map object: a box (half extents) or a Z cylinder
// (radius = half_extents.x, half height = half_extents.z), in the object's frame.
#include <btBulletCollisionCommon.h>

#include <memory>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::physics {

// Throws std::invalid_argument for an invalid object (slam::valid_object) or an unknown
// shape.
std::unique_ptr<btCollisionShape> map_object_shape(const slam::MapObject& object, double margin_m);

}  // namespace activemap::physics
