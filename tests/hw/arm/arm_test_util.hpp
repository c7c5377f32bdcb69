#pragma once
// Shared by the arm tests: the MICO model from assets/robot, loaded once.
#include <filesystem>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm::test {

inline std::filesystem::path mico_urdf() {
  return std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/robot/kinova_mico/urdf/m1n6s200_standalone.urdf";
}

inline const ArmModel& mico() {
  static const ArmModel model = ArmModel::load(mico_urdf());
  return model;
}

inline const ArmCollision& mico_collision() {  // desk at z = 0, no objects
  static const ArmCollision collision(mico());
  return collision;
}

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

}  // namespace activemap::hw::arm::test
