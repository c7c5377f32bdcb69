#include "activemap/slam/eval/object_solid.hpp"

#include <cmath>
#include <numbers>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::eval {

ObjectSolid ObjectSolid::cuboid(std::string name, std::string class_name,
                                const Eigen::Vector3d& centre, double yaw,
                                const Eigen::Vector3d& half_extents) {
  ObjectSolid s;
  s.name = std::move(name);
  s.class_name = std::move(class_name);
  s.shape = ObjectShape::cuboid;
  s.centre = centre;
  s.R_world_object = rotation_from_rpy(0.0, 0.0, yaw);
  s.half_extents = half_extents;
  return s;
}

ObjectSolid ObjectSolid::cylinder(std::string name, std::string class_name,
                                  const Eigen::Vector3d& centre, double radius,
                                  double half_height) {
  ObjectSolid s;
  s.name = std::move(name);
  s.class_name = std::move(class_name);
  s.shape = ObjectShape::cylinder;
  s.centre = centre;
  s.half_extents = Eigen::Vector3d(radius, radius, half_height);
  return s;
}

double ObjectSolid::yaw() const { return std::atan2(R_world_object(1, 0), R_world_object(0, 0)); }

double ObjectSolid::volume() const {
  if (is_cylinder()) return std::numbers::pi * radius() * radius() * 2.0 * half_extents.z();
  return 8.0 * half_extents.prod();
}

bool ObjectSolid::valid() const {
  if (!centre.allFinite() || !R_world_object.allFinite() || !half_extents.allFinite()) return false;
  if ((half_extents.array() <= 0.0).any()) return false;
  // A rotation: orthonormal within a loose tolerance.
  return ((R_world_object.transpose() * R_world_object - Eigen::Matrix3d::Identity())
              .cwiseAbs()
              .maxCoeff() < 1e-6);
}

}  // namespace activemap::slam::eval
