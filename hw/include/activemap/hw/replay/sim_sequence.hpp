#pragma once
// A simulated RGB-D sequence: the simulated camera along a scripted path (hw/sim/camera_path)
// with the arm's forward kinematics as odometry prior. Per frame, the true joints come from
// IK of the true camera pose (seeded by the previous frame's joints); the prior is FK of the
// joints read with the scene's encoder noise (seeded std::mt19937_64, one draw per joint per
// frame, as hw::SimArm does), and its covariance is J S_q J^T (J by finite differences of
// the camera pose over the joints). Frames whose pose the arm cannot reach have no prior.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_frame_prefetch.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw::replay {

struct SimSequenceOptions {
  std::string path = "orbit";      // camera_path name
  int frames = 0;                  // 0: the path's default
  double frame_rate_hz = 30.0;
  bool noise = true;               // sensor and detector models
  bool prior = true;               // arm FK prior on every reachable frame
  std::optional<uint64_t> seed;    // sensor, detector and encoder noise (default: the scene's)
  // Render on a thread of its own, up to two frames ahead of next() (sim::SimFramePrefetch):
  // the same frames; a skipped frame is rendered all the same. For a reader of every frame
  // (the viewer), not for sessions that skip.
  bool render_ahead = false;
};

class SimSequence final : public FrameSource {
 public:
  // Throws std::runtime_error for an unknown path, render::RenderError without GL,
  // arm::ArmError for a bad arm description.
  SimSequence(const sim::Scene& scene, SimSequenceOptions options);
  ~SimSequence() override;

  std::string name() const override;
  slam::PinholeCamera intrinsics() const override;
  FrameRead next() override;
  bool skip() override;
  std::optional<size_t> size() const override { return path_.size(); }

  size_t frames() const { return path_.size(); }
  // The true camera poses of the frames (simulation only: for evaluation).
  const std::vector<slam::Isometry3>& path() const { return path_; }
  double timestamp(size_t i) const { return static_cast<double>(i) / options_.frame_rate_hz; }
  int reachable_frames() const { return reachable_; }
  std::string renderer_name() const;

 private:
  sim::Scene scene_;
  SimSequenceOptions options_;
  std::vector<slam::Isometry3> path_;
  std::unique_ptr<sim::SimCamera> camera_;          // or, rendering ahead:
  std::unique_ptr<sim::SimFramePrefetch> ahead_;
  std::unique_ptr<arm::ArmModel> arm_;
  std::unique_ptr<arm::InverseKinematics> ik_;
  arm::JointVector q_seed_;
  std::mt19937_64 rng_;
  size_t cursor_ = 0;
  int reachable_ = 0;
};

}  // namespace activemap::hw::replay
