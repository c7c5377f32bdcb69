#pragma once
// The simulator's grasp world from a scene (what is really on the desk): the scene's true
// objects as physics::GraspObject (true shape, pose, size, mass; one friction for all, the
// scenes give none), every true cup a hollow cup when asked (placement), and the gripper's
// physics bodies from its geometry measured in the URDF.
#include <vector>

#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/physics/grasp_world.hpp"

namespace activemap::hw::grasp {

// Physics bodies of the gripper from its measured geometry; finger force limit in N.
physics::GripperBodies gripper_bodies(const GripperGeometry& g, double finger_force_n);
// The scene's true objects, in scene order; with hollow_cups every cylinder of class cup is
// a hollow cup (physics::GraspObject::hollow).
std::vector<physics::GraspObject> grasp_objects(const sim::Scene& scene, double friction, bool hollow_cups = false);

}  // namespace activemap::hw::grasp
