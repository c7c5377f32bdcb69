#pragma once
// The simulator's pipeline::Evaluation: the scene file's truth. The map is scored against
// the true objects (SPEC 6, a 10 cm match gate); a frame's true pose comes from the source
// that rendered it (a lookup by frame); an executed joint path is checked, every 20 ms of
// its motion, against the arm's collision with the true desk and objects.
#include <functional>
#include <memory>
#include <optional>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/pipeline/evaluation.hpp"

namespace activemap::pipeline::sim {

// An estimate whose centre is farther than this from a true object of its class is not
// that object: the true one counts as missed and the estimate as a false positive.
inline constexpr double kMatchGate_m = 0.10;

using TruePoseLookup = std::function<std::optional<slam::Isometry3>(const slam::RgbdFrame&)>;

class SceneEvaluation final : public Evaluation {
 public:
  // `scene` is copied; `arm_model` (optional: no path checks without it) must outlive this.
  SceneEvaluation(const hw::sim::Scene& scene, TruePoseLookup true_pose, const hw::arm::ArmModel* arm_model = nullptr);
  ~SceneEvaluation() override;

  std::string name() const override;
  std::optional<slam::Isometry3> truth_T_world_camera(const slam::RgbdFrame& frame) const override;
  std::optional<slam::eval::SceneObjectMetrics> score(const slam::ObjectMap& map) const override;
  std::string arm_path_collision(const hw::arm::JointPath& path) const override;

  const hw::sim::Scene& scene() const { return scene_; }

 private:
  hw::sim::Scene scene_;
  TruePoseLookup true_pose_;
  const hw::arm::ArmModel* model_;
  std::unique_ptr<hw::arm::ArmCollision> true_collision_;
};

}  // namespace activemap::pipeline::sim
