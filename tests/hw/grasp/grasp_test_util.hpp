#pragma once
// Shared by the grasp tests: the MICO model from assets/robot, its gripper, map objects.
#include <filesystem>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp::test {

inline const arm::ArmModel& mico() {
  static const arm::ArmModel model = arm::ArmModel::load(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                                         "assets/robot/kinova_mico/urdf/m1n6s200_standalone.urdf");
  return model;
}

inline const GripperGeometry& mico_gripper() {
  static const GripperGeometry g = gripper_geometry(mico());
  return g;
}

// One planner for the tests (its construction measures four finger shapes and loads the
// collision meshes of each); plan() sets its own collision scene every call.
inline GraspPlanner& planner() {
  static GraspPlanner p(mico(), mico_gripper());
  return p;
}

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

// An upright object standing on the desk z = 0: centre (x, y), yaw (rad), full size.
inline slam::MapObject standing(int id, const char* cls, slam::ObjectShape shape, double x, double y, double yaw,
                                const Eigen::Vector3d& size) {
  slam::MapObject o;
  o.id = id;
  o.class_name = cls;
  o.shape = shape;
  o.centre = Eigen::Vector3d(x, y, 0.5 * size.z());
  o.rpy = Eigen::Vector3d(0, 0, yaw);
  o.half_extents = 0.5 * size;
  return o;
}

}  // namespace activemap::hw::grasp::test
