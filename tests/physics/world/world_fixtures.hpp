#pragma once
// Shapes and maps shared by the physics world tests.
#include <Eigen/Geometry>

#include "activemap/physics/world.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::physics::test {

// The 8 corners of a box with half extents h around the model origin.
inline VirtualBodyShape box_hull(const Eigen::Vector3d& h) {
  VirtualBodyShape s;
  for (int i = 0; i < 8; ++i)
    s.points_m.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  return s;
}

inline VirtualBodyShape box_compound(const Eigen::Vector3d& h) {
  VirtualBodyShape s;
  s.boxes.emplace_back(Eigen::Isometry3d::Identity(), h);
  return s;
}

inline Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

inline slam::MapObject map_object(int id, slam::ObjectShape shape, const Eigen::Vector3d& centre,
                                  const Eigen::Vector3d& half_extents, double yaw = 0.0) {
  slam::MapObject o;
  o.id = id;
  o.class_name = shape == slam::ObjectShape::cylinder ? "cup" : "box";
  o.shape = shape;
  o.centre = centre;
  o.rpy = Eigen::Vector3d(0, 0, yaw);
  o.half_extents = half_extents;
  return o;
}

// A desk at z = 0 (normal up).
inline slam::ObjectMap desk_map() {
  slam::ObjectMap map;
  map.table.normal = Eigen::Vector3d::UnitZ();
  map.table.d = 0.0;
  return map;
}

}  // namespace activemap::physics::test
