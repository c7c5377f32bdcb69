#pragma once
// Which true object of the simulated scene a map object stands for: the nearest footprint
// centre (x-y) within a gate, greedy by distance over every map-true pair, each true object
// taken once. The simulator's business (which body to grasp, whose name to report): the
// robot's sessions never see it.
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

// For each map object, the index of its true object in scene.objects, or -1.
std::vector<int> match_map_to_scene(const slam::ObjectMap& map, const sim::Scene& scene, double gate_m);

}  // namespace activemap::hw::grasp
