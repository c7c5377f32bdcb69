#pragma once
// The AR physics world while the arm works (issue 16): physics::World with
//   - the object map's solids as static bodies (the living map, frame by frame),
//   - every arm link (and finger) as a kinematic body: the convex hull of its mesh
//     (hw/arm/arm_link_meshes.hpp, simplified), driven to forward kinematics of the joint
//     readings over each frame's physics steps (physics::World::drive_kinematic), so a
//     virtual model in the arm's way is pushed and the arm is never pushed back,
//   - the object in the hand (LivingMap::held) as a kinematic box or cylinder driven with
//     the hand: a virtual model standing on it rides along, and falls when it is taken away,
//   - the virtual models as dynamic bodies (add them through world()).
// Everything comes from the robot's belief (map, FK), so it runs the same on a real arm.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/physics/world.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::pipeline {

struct ArmArWorldOptions {
  physics::WorldConfig world;
  double link_hull_cell_m = 0.006;  // link meshes simplified to this grid for their hulls
};

class ArmArWorld {
 public:
  // The arm at joints q0 (rad). `model` must outlive this. Throws hw::arm::ArmError on
  // unreadable link meshes.
  ArmArWorld(const hw::arm::ArmModel& model, const hw::arm::JointVector& q0, ArmArWorldOptions options = {});

  physics::World& world() { return world_; }
  const physics::World& world() const { return world_; }

  // One frame: the map's static bodies (`map` without the held object), the arm driven to
  // FK(q), the held object (if any) driven to its pose in the hand, then dt_s of physics.
  void update(const hw::arm::JointVector& q, const slam::ObjectMap& map, const std::optional<slam::MapObject>& held,
              double dt_s);

  // The arm link a body is ("" when not an arm body), and the held object's body.
  std::string arm_body_name(physics::BodyId id) const;
  bool is_arm_body(physics::BodyId id) const { return link_of_body_.count(id) > 0; }
  std::optional<physics::BodyId> held_body() const { return held_body_; }
  const std::vector<physics::BodyId>& arm_bodies() const { return arm_bodies_; }
  const std::vector<hw::arm::ArmLinkMesh>& link_meshes() const { return meshes_; }

 private:
  const hw::arm::ArmModel& model_;
  physics::World world_;
  std::vector<hw::arm::ArmLinkMesh> meshes_;
  std::vector<physics::BodyId> arm_bodies_;  // one per mesh
  std::map<physics::BodyId, size_t> link_of_body_;
  std::optional<physics::BodyId> held_body_;
  int held_id_ = -1;
};

}  // namespace activemap::pipeline
