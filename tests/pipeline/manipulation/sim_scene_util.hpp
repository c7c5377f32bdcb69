#pragma once
// Small simulated desks for the pick and place sessions run in the simulator's grasp world:
// true objects standing on the desk z = 0, and the map objects at their true poses.
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "grasp_test_util.hpp"

namespace activemap::test {

inline hw::sim::SceneObject true_object(const char* name, const char* cls, hw::sim::Shape shape, double x, double y,
                                        double yaw, const Eigen::Vector3d& size, double mass) {
  hw::sim::SceneObject o;
  o.name = name;
  o.class_name = cls;
  o.shape = shape;
  o.position = Eigen::Vector2d(x, y);
  o.yaw = yaw;
  o.size = size;
  o.mass = mass;
  return o;
}

// The map object at the true object's pose, its centre moved by `offset` (x-y, m).
inline slam::MapObject as_map_object(const hw::sim::SceneObject& o, int id, const Eigen::Vector2d& offset = {0, 0}) {
  return hw::grasp::test::standing(id, o.class_name.c_str(),
                                   o.shape == hw::sim::Shape::kCuboid ? slam::ObjectShape::cuboid
                                                                      : slam::ObjectShape::cylinder,
                                   o.position.x() + offset.x(), o.position.y() + offset.y(), o.yaw, o.size);
}

inline hw::sim::Scene scene_of(std::vector<hw::sim::SceneObject> objects) {
  hw::sim::Scene s;
  s.objects = std::move(objects);
  s.arm.encoder_noise_rad = 0.0005;
  return s;
}

}  // namespace activemap::test
