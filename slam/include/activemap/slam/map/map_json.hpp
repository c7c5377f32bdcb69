#pragma once
// map.json (docs/formats.md): the object map as JSON. Writing is atomic; reading checks
// every field and throws MapFormatError naming the file and the bad field.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::slam {

class MapFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string object_map_to_json(const ObjectMap& map);
ObjectMap object_map_from_json(const std::string& text, const std::string& source = "map.json");
void write_object_map(const std::filesystem::path& file, const ObjectMap& map);
ObjectMap read_object_map(const std::filesystem::path& file);

}  // namespace activemap::slam
