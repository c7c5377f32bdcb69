#include "scene_exploration.hpp"

#include <exception>
#include <string>

#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/sim/simulated_rig.hpp"

namespace activemap::app {

Result<SceneExploration> explore_scene(const hw::sim::Scene& scene, const ExploreOptions& o,
                                       const std::function<void(const std::string&)>& progress) {
  auto kept = explore_scene_kept(scene, o, progress);
  if (!kept) return kept.status();
  return std::move(kept->explored);
}

Result<KeptExploration> explore_scene_kept(const hw::sim::Scene& scene, const ExploreOptions& o,
                                           const std::function<void(const std::string&)>& progress) {
  auto shapes = pipeline::default_shape_table();
  if (!shapes) return shapes.status();
  pipeline::sim::SimulatedRigOptions ro;
  ro.noise = o.noise;
  ro.noise_seed = o.noise_seed;
  ro.arm_seed = o.exploration.seed;
  ro.detector_model = hw::sim::parse_detector_model(o.detector_model);  // empty: the scene's
  auto rig = pipeline::sim::SimulatedRig::make(scene, ro);
  if (!rig) return rig.status();
  pipeline::sim::SimulatedRig& r = **rig;
  auto session = pipeline::ExplorationSession::create(r.camera(), r.arm(), r.detections(), std::move(*shapes),
                                                      r.workspace(), o.exploration, &r.evaluation());
  if (!session) return session.status().with_context(o.scene.string());
  KeptExploration out;
  try {
    (*session)->set_progress(progress);
    out.explored.result = (*session)->take_result();
  } catch (const std::exception& e) {
    return Status::failure("the exploration failed: " + std::string(e.what()));
  }
  out.explored.metrics = *r.evaluation().score(out.explored.result.map);
  out.rig = std::move(*rig);
  out.session = std::move(*session);
  return out;
}

}  // namespace activemap::app
