#include "activemap/pipeline/arm_ar_world.hpp"

#include <cmath>
#include <numbers>

namespace activemap::pipeline {
namespace {

constexpr double kKinematicDensity = 1000.0;  // kg/m^3; kinematic bodies ignore it

physics::VirtualBodyShape solid_shape(const slam::MapObject& o) {
  physics::VirtualBodyShape s;
  if (o.shape == slam::ObjectShape::cylinder) {
    const double r = o.half_extents.x(), h = o.half_extents.z();
    for (int k = 0; k < 32; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 32;
      for (double z : {-h, h}) s.points_m.push_back({r * std::cos(a), r * std::sin(a), z});
    }
  } else {
    s.boxes.push_back({Eigen::Isometry3d::Identity(), o.half_extents});
  }
  return s;
}

}  // namespace

ArmArWorld::ArmArWorld(const hw::arm::ArmModel& model, const hw::arm::JointVector& q0, ArmArWorldOptions options)
    : model_(model), world_(options.world), meshes_(hw::arm::load_arm_link_meshes(model, options.link_hull_cell_m)) {
  const std::vector<slam::Isometry3> poses = hw::arm::T_world_link_meshes(model, meshes_, q0);
  for (size_t i = 0; i < meshes_.size(); ++i) {
    physics::VirtualBodyShape shape;
    shape.points_m = meshes_[i].mesh.vertices;
    const physics::BodyId id = world_.add_virtual_body(shape, kKinematicDensity, poses[i], true);
    arm_bodies_.push_back(id);
    link_of_body_[id] = i;
  }
}

void ArmArWorld::update(const hw::arm::JointVector& q, const slam::ObjectMap& map,
                        const std::optional<slam::MapObject>& held, double dt_s) {
  slam::ObjectMap statics = map;
  if (held) {
    std::erase_if(statics.objects, [&](const slam::MapObject& o) { return o.id == held->id; });
  }
  world_.sync_map(statics);
  const std::vector<slam::Isometry3> poses = hw::arm::T_world_link_meshes(model_, meshes_, q);
  for (size_t i = 0; i < meshes_.size(); ++i) world_.drive_kinematic(arm_bodies_[i], poses[i]);
  if (held_body_ && (!held || held->id != held_id_)) {
    world_.remove_body(*held_body_);
    held_body_.reset();
    held_id_ = -1;
  }
  if (held) {
    if (!held_body_) {
      held_body_ = world_.add_virtual_body(solid_shape(*held), kKinematicDensity, held->T_world_object(), true);
      held_id_ = held->id;
    } else {
      world_.drive_kinematic(*held_body_, held->T_world_object());
    }
  }
  world_.step(dt_s);
}

std::string ArmArWorld::arm_body_name(physics::BodyId id) const {
  const auto it = link_of_body_.find(id);
  return it == link_of_body_.end() ? std::string() : meshes_[it->second].link;
}

}  // namespace activemap::pipeline
