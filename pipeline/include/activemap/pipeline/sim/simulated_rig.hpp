#pragma once
// The simulated desk as a robot rig: what a session needs from a real robot (the wrist
// camera as an hw::FrameSource, the arm as an hw::Arm, the detector as an
// hw::DetectionSource, the desk's workspace) plus the simulator's truth as a
// pipeline::Evaluation. This and SceneEvaluation are the pipeline's only simulator
// adapters; a real robot replaces the rig with its own camera, arm and detector.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

#include "activemap/hw/arm.hpp"
#include "activemap/hw/arm/sim_arm.hpp"
#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/pipeline/exploration_session.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::sim {
class WristCamera;
}

namespace activemap::pipeline::sim {

struct SimulatedRigOptions {
  bool noise = true;                   // sensor and detector models (and the scene's own switches)
  std::optional<uint64_t> noise_seed;  // overrides the scene's sensor and detector seeds
  uint64_t arm_seed = 1;               // mixed with the scene's arm seed: the encoder noise
  std::optional<hw::sim::DetectorModel> detector_model;  // overrides the scene's detector.model
};

class SimulatedRig {
 public:
  // Loads the scene file: bad input for an invalid scene (every problem as file:line) or an
  // arm that cannot be loaded; failure when the renderer cannot start (no GL).
  static Result<std::unique_ptr<SimulatedRig>> open(const std::filesystem::path& scene_file,
                                                    SimulatedRigOptions options = {});
  // The same from a loaded scene.
  static Result<std::unique_ptr<SimulatedRig>> make(const hw::sim::Scene& scene, SimulatedRigOptions options = {});
  ~SimulatedRig();

  hw::FrameSource& camera();
  hw::Arm& arm();
  hw::DetectionSource& detections();
  Workspace workspace() const;
  const Evaluation& evaluation() const { return *evaluation_; }

  // Simulation only.
  const hw::sim::Scene& scene() const { return scene_; }
  hw::SimArm& sim_arm() { return *arm_; }
  const hw::arm::ArmModel& arm_model() const { return *model_; }

 private:
  SimulatedRig() = default;
  hw::sim::Scene scene_;
  std::unique_ptr<hw::arm::ArmModel> model_;
  std::unique_ptr<hw::SimArm> arm_;
  std::unique_ptr<hw::sim::WristCamera> camera_;
  std::unique_ptr<hw::DetectionSource> detections_;
  std::unique_ptr<SceneEvaluation> evaluation_;
};

}  // namespace activemap::pipeline::sim
