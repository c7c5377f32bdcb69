#include "activemap/hw/arm/map_collision_scene.hpp"

#include <string>

namespace activemap::hw::arm {

CollisionScene collision_scene_from_map(const slam::ObjectMap& map, double desk_height, double margin_m,
                                       const std::vector<slam::WorldBox>& unexplained) {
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
    const slam::WorldBox& b = unexplained[i];
    if (!b.min.allFinite() || !b.max.allFinite() || (b.max - b.min).minCoeff() < 0.0) continue;
    Obstacle ob;
    ob.shape = Obstacle::Shape::kBox;
    ob.T_world_obstacle = slam::Isometry3::Identity();
    ob.T_world_obstacle.translation() = 0.5 * (b.min + b.max);
    ob.size = (b.max - b.min) + Eigen::Vector3d::Constant(2.0 * margin_m);
    ob.name = "unmapped " + std::to_string(i + 1) + " (seen in depth)";
    c.obstacles.push_back(std::move(ob));
  }
  return c;
}

}  // namespace activemap::hw::arm
