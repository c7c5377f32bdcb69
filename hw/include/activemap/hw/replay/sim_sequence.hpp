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
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw::replay {

struct SimSequenceOptions {
  std::string path = "orbit";      // camera_path name
  int frames = 0;                  // 0: the path's default
  double frame_rate_hz = 30.0;
  bool noise = true;               // sensor and detector models
  bool prior = true;               // arm FK prior on every reachable frame
  std::optional<uint64_t> seed;    // sensor, detector and encoder noise (default: the scene's)
};

struct SimSequenceFrame {
  slam::RgbdFrame frame;
  slam::Isometry3 T_world_camera_true = slam::Isometry3::Identity();
};

class SimSequence {
 public:
  // Throws std::runtime_error for an unknown path, render::RenderError without GL,
  // arm::ArmError for a bad arm description.
  SimSequence(const sim::Scene& scene, SimSequenceOptions options);
  ~SimSequence();
  size_t size() const { return path_.size(); }
  const std::vector<slam::Isometry3>& path() const { return path_; }
  SimSequenceFrame frame(size_t i);   // frames in order: i = 0, 1, ...
  int reachable_frames() const { return reachable_; }
  std::string renderer_name() const { return camera_->renderer_name(); }

 private:
  sim::Scene scene_;
  SimSequenceOptions options_;
  std::vector<slam::Isometry3> path_;
  std::unique_ptr<sim::SimCamera> camera_;
  std::unique_ptr<arm::ArmModel> arm_;
  std::unique_ptr<arm::InverseKinematics> ik_;
  arm::JointVector q_seed_;
  std::mt19937_64 rng_;
  int reachable_ = 0;
};

// Covariance (6x6, rotation rad then translation m, see slam::OdometryPrior) of the camera
// pose FK(q) for joint readings with independent noise sigma_rad.
Eigen::Matrix<double, 6, 6> fk_prior_covariance(const arm::ArmModel& model, const arm::JointVector& q,
                                                double sigma_rad);

}  // namespace activemap::hw::replay
