#include "activemap/hw/arm/map_collision_scene.hpp"

#include <string>

namespace activemap::hw::arm {

CollisionScene collision_scene_from_map(const slam::ObjectMap& map, double desk_height, double margin_m) {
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
  return c;
}

}  // namespace activemap::hw::arm
