#pragma once
// An exploration of a simulated scene: the scene's rig (pipeline/sim/simulated_rig.hpp)
// with explore's noise and seeds, the exploration session over it, and the map scored by
// the scene's truth. Used by `explore`, `bench` (in its workers) and `grasp`/`place --explore`.
#include <functional>
#include <string>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/status.hpp"
#include "commands.hpp"

namespace activemap::app {

struct SceneExploration {
  pipeline::ExploreResult result;
  slam::eval::SceneObjectMetrics metrics;  // the final map against the scene's truth
};

// Bad input: the arm cannot be loaded; failure: no renderer, or the session failed.
Result<SceneExploration> explore_scene(const hw::sim::Scene& scene, const ExploreOptions& options,
                                       const std::function<void(const std::string&)>& progress = {});

}  // namespace activemap::app
