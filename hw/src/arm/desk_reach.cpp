#include "activemap/hw/arm/desk_reach.hpp"

#include <algorithm>
#include <cmath>

namespace activemap::hw::arm {

DeskReachReport desk_reach(InverseKinematics& ik, const ArmCollision& collision, const sim::DeskSpec& desk,
                           const JointVector& seed, const DeskReachOptions& options) {
  DeskReachReport report;
  if (options.grid_m <= 0.0) throw ArmError("desk reach: grid must be positive");
  report.nx = std::max(1, static_cast<int>(std::round(desk.size.x() / options.grid_m)));
  report.ny = std::max(1, static_cast<int>(std::round(desk.size.y() / options.grid_m)));
  const Eigen::Vector2d lo = desk.min_corner();
  const ScopedIkRestarts restarts(ik, options.ik_restarts);
  const double dx = desk.size.x() / report.nx, dy = desk.size.y() / report.ny;
  for (int iy = 0; iy < report.ny; ++iy) {
    for (int ix = 0; ix < report.nx; ++ix) {
      DeskReachCell cell;
      cell.xy = lo + Eigen::Vector2d((ix + 0.5) * dx, (iy + 0.5) * dy);
      const Eigen::Vector3d target(cell.xy.x(), cell.xy.y(), desk.height);
      slam::Isometry3 T_world_camera;
      slam::camera_look_at(target + Eigen::Vector3d(0, 0, options.camera_height_m), target, &T_world_camera);
      const IkResult r = ik.reach_camera_pose(T_world_camera, seed);
      if (!r.ok) {
        cell.why = r.why;
      } else if (const CollisionReport c = collision.check(r.q); c.collides) {
        cell.why = c.str();
      } else {
        cell.reachable = true;
        cell.q = r.q;
        ++report.reachable;
      }
      report.cells.push_back(std::move(cell));
    }
  }
  return report;
}

}  // namespace activemap::hw::arm
