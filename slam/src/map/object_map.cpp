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

bool footprint_holds(const MapObject& o, const Eigen::Vector3d& p, double margin_m) {
  const double yaw = o.rpy.z();
  const Eigen::Vector2d d = p.head<2>() - o.centre.head<2>();
  const double u = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
  const double v = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  return std::abs(u) <= o.half_extents.x() + margin_m && std::abs(v) <= o.half_extents.y() + margin_m;
}

}  // namespace activemap::slam
