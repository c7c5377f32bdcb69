#include "activemap/hw/replay/sim_sequence.hpp"

#include <stdexcept>

#include "activemap/hw/arm/fk_prior.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/camera_path.hpp"

namespace activemap::hw::replay {

SimSequence::SimSequence(const sim::Scene& scene, SimSequenceOptions options)
    : scene_(scene), options_(std::move(options)) {
  sim::CameraPathOptions po;
  po.frames = options_.frames;
  auto path = sim::camera_path(scene_, options_.path, po);
  if (!path) throw std::runtime_error("unknown camera path '" + options_.path + "' (known: init, orbit, ring)");
  path_ = std::move(*path);
  sim::SimCameraOptions co;
  co.sensor_noise = options_.noise;
  co.detector_noise = options_.noise;
  co.seed = options_.seed;
  if (options_.render_ahead) {
    std::vector<slam::Isometry3> poses = path_;
    ahead_ = std::make_unique<sim::SimFramePrefetch>(scene_, co, std::move(poses), options_.frame_rate_hz);
  } else {
    camera_ = std::make_unique<sim::SimCamera>(scene_, co);
  }
  arm_ = std::make_unique<arm::ArmModel>(arm::load_arm_model(scene_.arm));
  ik_ = std::make_unique<arm::InverseKinematics>(*arm_);
  q_seed_ = arm_->home();
  rng_.seed(options_.seed ? *options_.seed : scene_.arm.seed);
}

SimSequence::~SimSequence() = default;

std::string SimSequence::renderer_name() const { return ahead_ ? ahead_->renderer_name() : camera_->renderer_name(); }

std::string SimSequence::name() const {
  return "sim:" + scene_.file.filename().string() + " path " + options_.path;
}

slam::PinholeCamera SimSequence::intrinsics() const { return scene_.camera.intrinsics; }

bool SimSequence::skip() {
  if (cursor_ >= path_.size()) return false;
  ++cursor_;
  if (ahead_) ahead_->next();  // rendered ahead all the same: taken and dropped
  return true;
}

FrameRead SimSequence::next() {
  FrameRead out;
  if (cursor_ >= path_.size()) {
    out.why = "end of the " + options_.path + " path (" + std::to_string(path_.size()) + " frames)";
    return out;
  }
  const size_t i = cursor_++;
  const slam::Isometry3& T = path_[i];
  const double t = timestamp(i);
  sim::SimFrame f = ahead_ ? ahead_->next() : camera_->capture(T, i, t);
  out.kind = FrameRead::Kind::kFrame;
  out.index = i;
  out.frame.timestamp = t;
  out.frame.index = i;
  out.frame.bgr = f.bgr;
  out.frame.depth = f.depth;
  out.frame.K = f.K;
  out.frame.detections = std::move(f.detections);
  // Encoder readings: one draw per joint per frame, whether or not the pose is reachable.
  std::normal_distribution<double> noise(0.0, scene_.arm.encoder_noise_rad);
  arm::JointVector dq(static_cast<Eigen::Index>(arm_->dof()));
  for (Eigen::Index j = 0; j < dq.size(); ++j) dq[j] = noise(rng_);
  if (options_.prior) {
    const arm::IkResult ik = ik_->reach_camera_pose(T, q_seed_);
    if (ik.ok) {
      q_seed_ = ik.q;
      ++reachable_;
      slam::OdometryPrior prior;
      prior.T_world_camera = arm_->T_world_camera(ik.q + dq);
      prior.covariance = arm::fk_prior_covariance(*arm_, ik.q, std::max(scene_.arm.encoder_noise_rad, 1e-6));
      out.frame.prior = prior;
    }
  }
  return out;
}

}  // namespace activemap::hw::replay
