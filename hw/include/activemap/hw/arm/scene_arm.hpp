#pragma once
// The arm of a scene file: its model (URDF, base pose, camera mount, home), the collision
// scene (desk plane, object solids) and the simulated arm.
#include <memory>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/sim_arm.hpp"
#include "activemap/hw/sim/scene.hpp"

namespace activemap::hw::arm {

ArmModelOptions arm_model_options(const sim::ArmSpec& spec);
// Throws ArmError (no URDF, bad URDF, home joints of the wrong size or outside limits).
ArmModel load_arm_model(const sim::ArmSpec& spec);
// The desk plane and every object's ground-truth solid (cuboid / cylinder).
CollisionScene collision_scene(const sim::Scene& scene);
// The simulated arm at the model's home, with the scene's encoder noise and seed.
std::unique_ptr<SimArm> make_sim_arm(const ArmModel& model, const sim::ArmSpec& spec);

}  // namespace activemap::hw::arm
