#pragma once
// An upright map object standing on the desk z = 0, for the manipulation tests.
#include <Eigen/Core>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::test {

// centre (x, y) in m, yaw in degrees, full size in m.
inline slam::MapObject standing_object(int id, const char* cls, slam::ObjectShape shape, double x, double y,
                                       double yaw_deg, const Eigen::Vector3d& size) {
  slam::MapObject o;
  o.id = id;
  o.class_name = cls;
  o.shape = shape;
  o.centre = Eigen::Vector3d(x, y, 0.5 * size.z());
  o.rpy = Eigen::Vector3d(0, 0, yaw_deg * 3.14159265358979323846 / 180.0);
  o.half_extents = 0.5 * size;
  return o;
}

}  // namespace activemap::test
