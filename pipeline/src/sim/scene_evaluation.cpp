#include "activemap/pipeline/sim/scene_evaluation.hpp"

#include <algorithm>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/ground_truth.hpp"
#include "activemap/slam/eval/map_solids.hpp"

namespace activemap::pipeline::sim {

SceneEvaluation::SceneEvaluation(const hw::sim::Scene& scene, TruePoseLookup true_pose,
                                 const hw::arm::ArmModel* arm_model)
    : scene_(scene), true_pose_(std::move(true_pose)), model_(arm_model) {
  if (model_) {
    // The true scene with no safety margin: a hit is a real contact.
    hw::arm::ArmCollisionOptions co;
    co.obstacle_margin_m = 0.0;
    co.desk_margin_m = 0.0;
    co.self_collision = false;  // the planner's business; the truth adds the scene
    true_collision_ = std::make_unique<hw::arm::ArmCollision>(*model_, co);
    true_collision_->set_scene(hw::arm::collision_scene(scene_));
  }
}

SceneEvaluation::~SceneEvaluation() = default;

std::string SceneEvaluation::name() const { return "the truth of " + scene_.file.filename().string(); }

std::optional<slam::Isometry3> SceneEvaluation::truth_T_world_camera(const slam::RgbdFrame& frame) const {
  return true_pose_ ? true_pose_(frame) : std::nullopt;
}

std::optional<slam::eval::SceneObjectMetrics> SceneEvaluation::score(const slam::ObjectMap& map) const {
  slam::eval::ObjectMetricOptions mo;
  mo.max_match_distance = kMatchGate_m;
  return slam::eval::evaluate_objects(slam::eval::map_solids(map), hw::sim::truth_solids(scene_), mo);
}

std::string SceneEvaluation::arm_path_collision(const hw::arm::JointPath& path) const {
  if (!true_collision_ || path.empty()) return {};
  const double duration = path.duration_s();
  for (double t = 0.0;; t += 0.02) {
    const double at = std::min(t, duration);
    const hw::arm::CollisionReport r = true_collision_->check(hw::arm::sample_path(*model_, path, at));
    if (r.collides) return r.str();
    if (at >= duration) break;
  }
  return {};
}

}  // namespace activemap::pipeline::sim
