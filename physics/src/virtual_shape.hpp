#pragma once
// The Bullet collision shape of a virtual body (convex hull of its points, or a compound
// of boxes), expressed in the body's principal frame (origin at the centre of mass), with
// its volume and unit-density principal moments of inertia.
#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "activemap/physics/world.hpp"

namespace activemap::physics {

struct BuiltShape {
  std::vector<std::unique_ptr<btCollisionShape>> parts;  // parts.back() is the root
  btCollisionShape* root() const { return parts.back().get(); }
  Eigen::Isometry3d T_model_com = Eigen::Isometry3d::Identity();
  double volume_m3 = 0.0;
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // per unit density
  double inner_radius_m = 0.0;  // a lower bound on the solid's thickness / 2 (for CCD)
};

// Throws std::invalid_argument on non-finite numbers, a non-positive box half extent, or
// a hull of fewer than 4 non-coplanar points.
BuiltShape build_virtual_shape(const VirtualBodyShape& shape, double margin_m);

}  // namespace activemap::physics
