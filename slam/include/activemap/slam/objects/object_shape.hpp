#pragma once
// The solid that stands for an object in the map (SPEC 2.5): cuboid or cylinder.
#include <optional>
#include <string_view>

namespace activemap::slam {

enum class ObjectShape { unknown, cuboid, cylinder };

inline const char* to_string(ObjectShape s) {
  switch (s) {
    case ObjectShape::cuboid:
      return "cuboid";
    case ObjectShape::cylinder:
      return "cylinder";
    default:
      return "unknown";
  }
}

// "cuboid" | "cylinder" -> the shape; anything else -> nullopt.
inline std::optional<ObjectShape> parse_object_shape(std::string_view s) {
  if (s == "cuboid") return ObjectShape::cuboid;
  if (s == "cylinder") return ObjectShape::cylinder;
  return std::nullopt;
}

}  // namespace activemap::slam
