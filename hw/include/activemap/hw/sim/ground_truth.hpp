#pragma once
// Ground truth of a simulated frame as JSON (gt.json, docs/formats.md): camera pose and
// intrinsics, the desk, and every object's solid (centre, yaw, quaternion, full size,
// half extents) with the number of pixels it covers in this frame.
#include <string>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/slam/eval/object_solid.hpp"

namespace activemap::hw::sim {

std::string ground_truth_json(const Scene& scene, const SimFrame& frame);

// The scene's true objects as solids for the metrics (SPEC 6), by their names.
std::vector<slam::eval::ObjectSolid> truth_solids(const Scene& scene);

}  // namespace activemap::hw::sim
