#include "activemap/hw/arm/scene_arm.hpp"

namespace activemap::hw::arm {

ArmModelOptions arm_model_options(const sim::ArmSpec& spec) {
  ArmModelOptions o;
  o.T_world_base = spec.T_world_base;
  if (spec.has_camera_mount) o.T_ee_camera = spec.T_ee_camera;
  if (!spec.home_joints.empty())
    o.home = Eigen::Map<const Eigen::VectorXd>(spec.home_joints.data(), static_cast<Eigen::Index>(spec.home_joints.size()));
  return o;
}

ArmModel load_arm_model(const sim::ArmSpec& spec) {
  if (spec.urdf.empty()) throw ArmError("the scene names no arm URDF");
  return ArmModel::load(spec.urdf, arm_model_options(spec));
}

CollisionScene collision_scene(const sim::Scene& scene) {
  CollisionScene c;
  c.has_desk = true;
  c.desk_height = scene.desk.height;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    Obstacle ob;
    ob.shape = o.shape == sim::Shape::kCylinder ? Obstacle::Shape::kCylinder : Obstacle::Shape::kBox;
    ob.T_world_obstacle = scene.T_world_object(i);
    ob.size = o.size;
    ob.name = o.name.empty() ? "object " + std::to_string(i) : o.name;
    c.obstacles.push_back(std::move(ob));
  }
  return c;
}

std::unique_ptr<SimArm> make_sim_arm(const ArmModel& model, const sim::ArmSpec& spec) {
  return std::make_unique<SimArm>(model, model.home(), spec.encoder_noise_rad, spec.seed);
}

}  // namespace activemap::hw::arm
