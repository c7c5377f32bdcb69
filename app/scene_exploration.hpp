#pragma once
// An exploration of a simulated scene: the scene's rig (pipeline/sim/simulated_rig.hpp)
// with explore's noise and seeds, the exploration session over it, and the map scored by
// the scene's truth. Used by `explore`, `bench` (in its workers) and `grasp`/`place --explore`.
#include <functional>
#include <memory>
#include <string>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/sim/simulated_rig.hpp"
#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/status.hpp"
#include "commands.hpp"

namespace activemap::app {

struct SceneExploration {
  pipeline::ExploreResult result;
  slam::eval::SceneObjectMetrics metrics;  // the final map against the scene's truth
};

// The same, with the rig and the session kept for what comes after the exploration (the
// mission session maps on with the session's map builder and moves the rig's arm on).
struct KeptExploration {
  std::unique_ptr<pipeline::sim::SimulatedRig> rig;
  std::unique_ptr<pipeline::ExplorationSession> session;
  SceneExploration explored;
};
Result<KeptExploration> explore_scene_kept(const hw::sim::Scene& scene, const ExploreOptions& options,
                                           const std::function<void(const std::string&)>& progress = {});

// Bad input: the arm cannot be loaded; failure: no renderer, or the session failed.
Result<SceneExploration> explore_scene(const hw::sim::Scene& scene, const ExploreOptions& options,
                                       const std::function<void(const std::string&)>& progress = {});

// explore's run folder for an exploration (map.json, map.glb, overlay.png, metrics, trajectory.tum,
// views.json, top_view.png, entropy.png, report.md, run.json); loop_s: the exploration's time.
void write_explore_run(const std::filesystem::path& out, const hw::sim::Scene& scene, const ExploreOptions& options,
                       const SceneExploration& explored, double loop_s);

}  // namespace activemap::app
