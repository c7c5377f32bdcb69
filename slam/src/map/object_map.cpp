#include "activemap/slam/map/object_map.hpp"

#include <cmath>
#include <numbers>

namespace activemap::slam {

double MapObject::volume() const {
  if (shape == ObjectShape::cylinder) return std::numbers::pi * radius() * radius() * 2.0 * half_height();
  return 8.0 * half_extents.prod();
}

const MapObject* ObjectMap::find(int id) const {
  for (const auto& o : objects)
    if (o.id == id) return &o;
  return nullptr;
}

bool valid_object(const MapObject& o) {
  return o.shape != ObjectShape::unknown && o.centre.allFinite() && o.rpy.allFinite() && o.half_extents.allFinite() &&
         o.half_extents.minCoeff() > 0.0 && std::isfinite(o.entropy) && std::isfinite(o.completeness);
}

}  // namespace activemap::slam
