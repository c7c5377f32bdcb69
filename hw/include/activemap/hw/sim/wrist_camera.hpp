#pragma once
// The simulated wrist camera as an hw::FrameSource: each next() renders the scene (with
// the sensor and detector models) from where the simulated arm's camera truly is at that
// moment, stamped with the arm's clock; the frames count up from 0 (the noise of frame i
// is seeded by the scene seed and i). It carries no pose prior: the arm's FK prior is the
// session's to attach, from the arm's reading, as it would be on a real robot. The true
// pose of each frame it rendered is kept for evaluation (true_T_world_camera).
#include <memory>
#include <optional>
#include <unordered_map>

#include "activemap/hw/arm/sim_arm.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/hw/sim/sim_camera.hpp"

namespace activemap::hw::sim {

class WristCamera final : public FrameSource {
 public:
  // `arm` must outlive the camera. Throws render::RenderError (no GL) or std::runtime_error
  // (an unreadable texture), as SimCamera does.
  WristCamera(const Scene& scene, SimCameraOptions options, const SimArm& arm);
  ~WristCamera() override;

  std::string name() const override;
  slam::PinholeCamera intrinsics() const override;
  FrameRead next() override;

  // Simulation only: where the camera was for frame `index` (nullopt: not rendered here).
  std::optional<slam::Isometry3> true_T_world_camera(uint64_t index) const;
  const SimCamera& camera() const { return *camera_; }

 private:
  std::unique_ptr<SimCamera> camera_;
  const SimArm& arm_;
  std::string scene_name_;
  uint64_t next_index_ = 0;
  std::unordered_map<uint64_t, slam::Isometry3> truth_;
};

}  // namespace activemap::hw::sim
