// Explores the default desk through the public API of activemap_pipeline and prints the
// mapped objects. This is the seam to copy for your own robot: replace the simulated rig's
// camera, arm and detector with your hw::FrameSource, hw::Arm and hw::DetectionSource,
// and the workspace with your desk's measurements; the session does not change.
//   explore_default [SCENE.yaml] [NBV_STEPS]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/sim/simulated_rig.hpp"

namespace pl = activemap::pipeline;

int main(int argc, char** argv) {
  const std::string scene = argc > 1 ? argv[1] : "assets/scenes/default.yaml";
  pl::ExplorationOptions options;  // the object-driven strategy of the paper
  char* end = nullptr;
  options.steps = argc > 2 ? static_cast<int>(std::strtol(argv[2], &end, 10)) : 10;
  if (argc > 2 && (end == argv[2] || *end != '\0')) {
    std::fprintf(stderr, "explore_default: NBV_STEPS must be a whole number, got '%s'\n", argv[2]);
    return 2;
  }

  // The robot: here the simulated desk's wrist camera, arm and detector.
  auto rig = pl::sim::SimulatedRig::open(scene);
  if (!rig) {
    std::fprintf(stderr, "explore_default: %s\n", rig.why().c_str());
    return rig.status().kind() == activemap::ErrorKind::kBadInput ? 2 : 1;
  }
  auto shapes = pl::default_shape_table();
  if (!shapes) {
    std::fprintf(stderr, "explore_default: %s\n", shapes.why().c_str());
    return 1;
  }
  pl::sim::SimulatedRig& robot = **rig;

  // The session: truth only through the (optional) evaluation, for the score at the end.
  auto session = pl::ExplorationSession::create(robot.camera(), robot.arm(), robot.detections(), std::move(*shapes),
                                                robot.workspace(), options, &robot.evaluation());
  if (!session) {
    std::fprintf(stderr, "explore_default: %s\n", session.why().c_str());
    return 1;
  }
  (*session)->set_progress([](const std::string& line) { std::printf("%s\n", line.c_str()); });
  while ((*session)->step()) {
  }
  const pl::ExploreResult& result = (*session)->result();

  std::printf("%zu views, stopped: %s\n", result.views.size(), result.stop_reason.c_str());
  for (const auto& o : result.map.objects)
    std::printf("  %-12s %-8s centre (%.3f, %.3f, %.3f) m, size %.3f x %.3f x %.3f m\n", o.class_name.c_str(),
                activemap::slam::to_string(o.shape), o.centre.x(), o.centre.y(), o.centre.z(), 2 * o.half_extents.x(),
                2 * o.half_extents.y(), 2 * o.half_extents.z());
  if (const auto score = robot.evaluation().score(result.map))
    std::printf("against the truth: mean 3D IoU %.3f, %d of %zu objects matched\n", score->mean_iou3d,
                score->matched, score->rows.size());
  return result.map.objects.empty() ? 1 : 0;
}
