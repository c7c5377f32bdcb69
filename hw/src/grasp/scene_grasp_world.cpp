#include "activemap/hw/grasp/scene_grasp_world.hpp"

namespace activemap::hw::grasp {

physics::GripperBodies gripper_bodies(const GripperGeometry& g, double finger_force_n) {
  physics::GripperBodies b;
  b.max_opening_m = g.max_opening_m;
  b.pad_thickness_m = g.pad_thickness_m;
  b.pad_width_m = g.pad_width_m;
  b.pad_length_m = g.pad_length_m;
  b.pad_centre_y_m = g.pad_centre_y_m;
  b.pad_front_z_m = g.pad_front_z_m;
  b.palm_min = g.palm_min;
  b.palm_max = g.palm_max;
  b.palm_face_min = g.palm_face_min;
  b.palm_face_max = g.palm_face_max;
  b.finger_force_n = finger_force_n;
  return b;
}

std::vector<physics::GraspObject> grasp_objects(const sim::Scene& scene, double friction, bool hollow_cups) {
  std::vector<physics::GraspObject> out;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::SceneObject& o = scene.objects[i];
    physics::GraspObject g;
    g.name = o.name;
    g.shape = o.shape == sim::Shape::kCylinder ? slam::ObjectShape::cylinder : slam::ObjectShape::cuboid;
    g.T_world_object = scene.T_world_object(i);
    g.size = o.size;
    g.mass_kg = o.mass;
    g.friction = friction;
    g.hollow = hollow_cups && o.class_name == "cup" && g.shape == slam::ObjectShape::cylinder;
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace activemap::hw::grasp
