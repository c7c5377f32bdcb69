#pragma once
// How much of the desk the wrist camera can see from above: on a grid over the desk
// (cell centres, 10 cm), the camera 40 cm above the surface looking straight down (image
// down = world -x, towards the base), reachable by IK and free of collision.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::arm {

struct DeskReachOptions {
  double grid_m = 0.10;           // cell size, m
  double camera_height_m = 0.40;  // above the desk surface, m
  int ik_restarts = 4;            // IK restarts per cell (the IK's setting is restored)
};

struct DeskReachCell {
  Eigen::Vector2d xy{0, 0};       // cell centre on the desk (world), m
  bool reachable = false;
  std::string why;                // when not reachable: IK's reason or the collision
  JointVector q;                  // when reachable
};

struct DeskReachReport {
  int nx = 0, ny = 0;             // cells along world x, y; cells[iy * nx + ix]
  std::vector<DeskReachCell> cells;
  int reachable = 0;
  double fraction() const { return cells.empty() ? 0.0 : static_cast<double>(reachable) / cells.size(); }
};

DeskReachReport desk_reach(InverseKinematics& ik, const ArmCollision& collision, const sim::DeskSpec& desk,
                           const JointVector& seed, const DeskReachOptions& options = {});

}  // namespace activemap::hw::arm
