#pragma once
// A solid (estimated or true object) as the metrics of SPEC 6 see it: world frame, metres.
#include <Eigen/Core>
#include <string>

#include "activemap/slam/objects/object_shape.hpp"

namespace activemap::slam::eval {

struct ObjectSolid {
  std::string name;                         // an id for reports (true objects: the scene name)
  std::string class_name;                   // matching is within a class
  ObjectShape shape = ObjectShape::cuboid;  // unknown is treated as cuboid
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();              // world, m
  Eigen::Matrix3d R_world_object = Eigen::Matrix3d::Identity();  // R = Rz(yaw) Ry(pitch) Rx(roll)
  // Half extents in the object frame, m. Cylinder: (radius, radius, half height); its
  // axis is taken as the world z axis (objects stand upright on the desk) and its
  // rotation is ignored by the IoUs.
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();

  static ObjectSolid cuboid(std::string name, std::string class_name, const Eigen::Vector3d& centre,
                            double yaw, const Eigen::Vector3d& half_extents);
  static ObjectSolid cylinder(std::string name, std::string class_name,
                              const Eigen::Vector3d& centre, double radius, double half_height);

  bool is_cylinder() const { return shape == ObjectShape::cylinder; }
  double radius() const { return half_extents.x(); }
  // Yaw of the object x axis in the world x-y plane (rad, (-pi, pi]).
  double yaw() const;
  double volume() const;  // m^3
  // Finite centre, rotation and extents, extents > 0.
  bool valid() const;
};

}  // namespace activemap::slam::eval
