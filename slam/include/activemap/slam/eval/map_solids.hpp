#pragma once
// The object map's objects as solids for the metrics (SPEC 6), named "<class>_<id>".
#include <vector>

#include "activemap/slam/eval/object_solid.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam::eval {

std::vector<ObjectSolid> map_solids(const ObjectMap& map);

}  // namespace activemap::slam::eval
