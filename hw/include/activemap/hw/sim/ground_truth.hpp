#pragma once
// Ground truth of a simulated frame as JSON (gt.json, docs/formats.md): camera pose and
// intrinsics, the desk, and every object's solid (centre, yaw, quaternion, full size,
// half extents) with the number of pixels it covers in this frame.
#include <string>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/hw/sim/sim_camera.hpp"

namespace activemap::hw::sim {

std::string ground_truth_json(const Scene& scene, const SimFrame& frame);

}  // namespace activemap::hw::sim
