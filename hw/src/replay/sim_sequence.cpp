#include "activemap/hw/replay/sim_sequence.hpp"

#include <stdexcept>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/camera_path.hpp"

namespace activemap::hw::replay {

namespace {
// e = [Log(R0^T R); t - t0] of T against T0.
Eigen::Matrix<double, 6, 1> pose_error(const slam::Isometry3& T0, const slam::Isometry3& T) {
  Eigen::Matrix<double, 6, 1> e;
  const Eigen::AngleAxisd aa(T0.rotation().transpose() * T.rotation());
  e.head<3>() = aa.angle() * aa.axis();
  e.tail<3>() = T.translation() - T0.translation();
  return e;
}
}  // namespace

Eigen::Matrix<double, 6, 6> fk_prior_covariance(const arm::ArmModel& model, const arm::JointVector& q,
                                                double sigma_rad) {
  const slam::Isometry3 T0 = model.T_world_camera(q);
  Eigen::MatrixXd J(6, q.size());
  constexpr double h = 1e-6;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    arm::JointVector qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    J.col(j) = (pose_error(T0, model.T_world_camera(qp)) - pose_error(T0, model.T_world_camera(qm))) / (2 * h);
  }
  Eigen::Matrix<double, 6, 6> C = sigma_rad * sigma_rad * J * J.transpose();
  // Floor: a 6-DoF arm has a full-rank Jacobian away from singularities; keep C invertible.
  C.diagonal().head<3>().array() += 1e-10;
  C.diagonal().tail<3>().array() += 1e-10;
  return C;
}

SimSequence::SimSequence(const sim::Scene& scene, SimSequenceOptions options)
    : scene_(scene), options_(std::move(options)) {
  sim::CameraPathOptions po;
  po.frames = options_.frames;
  auto path = sim::camera_path(scene_, options_.path, po);
  if (!path) throw std::runtime_error("unknown camera path '" + options_.path + "' (known: init, orbit)");
  path_ = std::move(*path);
  sim::SimCameraOptions co;
  co.sensor_noise = options_.noise;
  co.detector_noise = options_.noise;
  co.seed = options_.seed;
  camera_ = std::make_unique<sim::SimCamera>(scene_, co);
  arm_ = std::make_unique<arm::ArmModel>(arm::load_arm_model(scene_.arm));
  ik_ = std::make_unique<arm::InverseKinematics>(*arm_);
  q_seed_ = arm_->home();
  rng_.seed(options_.seed ? *options_.seed : scene_.arm.seed);
}

SimSequence::~SimSequence() = default;

SimSequenceFrame SimSequence::frame(size_t i) {
  SimSequenceFrame out;
  const slam::Isometry3& T = path_.at(i);
  const double t = static_cast<double>(i) / options_.frame_rate_hz;
  sim::SimFrame f = camera_->capture(T, i, t);
  out.T_world_camera_true = T;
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
      prior.covariance = fk_prior_covariance(*arm_, ik.q, std::max(scene_.arm.encoder_noise_rad, 1e-6));
      out.frame.prior = prior;
    }
  }
  return out;
}

}  // namespace activemap::hw::replay
