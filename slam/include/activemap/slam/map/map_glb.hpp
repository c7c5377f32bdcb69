#pragma once
// map.glb: the object map as a binary glTF 2.0 file (one mesh per object: a box or a
// 48-segment cylinder, coloured by class), openable in any glTF viewer. glTF is y-up;
// the scene's root node turns the world's z-up into it. Written atomically.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

// A stable colour per class name (linear RGB in [0, 1]).
std::array<float, 3> class_colour(const std::string& class_name);

std::vector<uint8_t> object_map_to_glb(const ObjectMap& map);
void write_object_map_glb(const std::filesystem::path& file, const ObjectMap& map);

}  // namespace activemap::slam
