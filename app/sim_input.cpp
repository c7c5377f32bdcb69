#include "sim_input.hpp"

#include <cstdio>

#include "activemap/render/render_error.hpp"
#include "commands.hpp"

namespace activemap::app {

std::optional<SimInput> open_sim_sequence_for_command(const std::string& command, const hw::sim::Scene& scene,
                                                      const hw::replay::SimSequenceOptions& options, int* rc) {
  SimInput in;
  try {
    in.sequence = std::make_unique<hw::replay::SimSequence>(scene, options);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap %s: the renderer failed: %s\n", command.c_str(), e.what());
    *rc = kExitFailure;
    return std::nullopt;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap %s: %s\n", command.c_str(), e.what());
    *rc = kExitBadInput;
    return std::nullopt;
  }
  const hw::replay::SimSequence* s = in.sequence.get();
  for (size_t i = 0; i < s->frames(); ++i) in.truth.push_back({s->timestamp(i), s->path()[i]});
  in.evaluation = std::make_unique<pipeline::sim::SceneEvaluation>(
      scene, [s](const slam::RgbdFrame& f) -> std::optional<slam::Isometry3> {
        if (f.index >= s->frames()) return std::nullopt;
        return s->path()[f.index];
      });
  return in;
}

}  // namespace activemap::app
