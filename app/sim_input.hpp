#pragma once
// A command's simulated sequence (--scene with --views / --path): the frame source, its true
// path with the frame times, and the scene's evaluation (the true pose of a frame by its
// index). On failure prints "activemap <command>: ..." and returns the exit code in *rc:
// 1 when the renderer fails, 2 for a bad path or arm.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "activemap/slam/eval/trajectory_metrics.hpp"

namespace activemap::app {

struct SimInput {
  std::unique_ptr<hw::replay::SimSequence> sequence;
  std::vector<slam::eval::StampedPose> truth;  // the path, at the frames' timestamps
  std::unique_ptr<pipeline::sim::SceneEvaluation> evaluation;
};

std::optional<SimInput> open_sim_sequence_for_command(const std::string& command, const hw::sim::Scene& scene,
                                                      const hw::replay::SimSequenceOptions& options, int* rc);

}  // namespace activemap::app
