#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::sim {

const char* shape_name(Shape s) { return s == Shape::kCylinder ? "cylinder" : "cuboid"; }

slam::Isometry3 SceneObject::T_world_object(double desk_z) const {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(position.x(), position.y(), desk_z + 0.5 * size.z());
  return T;
}

}  // namespace activemap::hw::sim
