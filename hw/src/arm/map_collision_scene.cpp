#include "activemap/hw/arm/map_collision_scene.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

namespace activemap::hw::arm {

CollisionScene collision_scene_from_map(const slam::ObjectMap& map, double desk_height, double margin_m,
                                       const std::vector<slam::DeskBox>& unexplained) {
  CollisionScene c;
  c.has_desk = true;
  c.desk_height = desk_height;
  for (const auto& o : map.objects) {
    if (!slam::valid_object(o)) continue;
    Obstacle ob;
    ob.shape = o.shape == slam::ObjectShape::cylinder ? Obstacle::Shape::kCylinder : Obstacle::Shape::kBox;
    ob.T_world_obstacle = o.T_world_object();
    ob.size = 2.0 * o.half_extents + Eigen::Vector3d::Constant(2.0 * margin_m);
    ob.name = o.class_name + "_" + std::to_string(o.id) + " (map)";
    c.obstacles.push_back(std::move(ob));
  }
  for (size_t i = 0; i < unexplained.size(); ++i) {
    const slam::DeskBox& b = unexplained[i];
    const slam::OrientedRect2& f = b.footprint;
    if (!f.centre.allFinite() || !std::isfinite(f.yaw) || !f.half_extent.allFinite() || !std::isfinite(b.bottom_z) ||
        !std::isfinite(b.top_z) || f.half_extent.minCoeff() < 0.0 || b.top_z < b.bottom_z)
      continue;
    Obstacle ob;
    ob.shape = Obstacle::Shape::kBox;
    ob.T_world_obstacle = slam::Isometry3::Identity();
    ob.T_world_obstacle.linear() = Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ob.T_world_obstacle.translation() = Eigen::Vector3d(f.centre.x(), f.centre.y(), 0.5 * (b.bottom_z + b.top_z));
    ob.size = Eigen::Vector3d(2.0 * f.half_extent.x(), 2.0 * f.half_extent.y(), b.top_z - b.bottom_z) +
              Eigen::Vector3d::Constant(2.0 * margin_m);
    ob.name = "unmapped " + std::to_string(i + 1) + " (seen in depth)";
    c.obstacles.push_back(std::move(ob));
  }
  return c;
}

}  // namespace activemap::hw::arm
