#include "activemap/hw/arm/sim_arm.hpp"

#include <cmath>
#include <sstream>

namespace activemap::hw {

SimArm::SimArm(const arm::ArmModel& model, const arm::JointVector& start, double encoder_noise_rad, uint64_t seed)
    : model_(model), noise_rad_(std::max(0.0, encoder_noise_rad)), rng_(seed) {
  teleport(start);
}

void SimArm::teleport(const arm::JointVector& q) {
  model_.check_size(q);
  const auto inside = model_.into_limits(q);
  if (!inside) throw arm::ArmError("SimArm: joints outside the joint limits");
  q_true_ = *inside;
}

ArmSample SimArm::sample_at(const arm::JointVector& q_true, double t_s) {
  ArmSample s;
  s.t_s = t_s;
  s.q = q_true;
  if (noise_rad_ > 0.0) {
    std::normal_distribution<double> noise(0.0, noise_rad_);
    for (Eigen::Index i = 0; i < s.q.size(); ++i) s.q[i] += noise(rng_);
  }
  s.q = model_.wrap(s.q);
  s.T_world_camera = model_.T_world_camera(s.q);
  s.q_commanded = q_true;  // the simulated arm follows its setpoint exactly
  return s;
}

ArmSample SimArm::read() { return sample_at(q_true_, t_s_); }

ExecuteResult SimArm::execute(const arm::JointPath& path, const ArmSampleCallback& on_sample, double frame_period_s) {
  ExecuteResult result;
  if (path.empty()) {
    result.ok = true;
    return result;
  }
  for (const auto& q : path.q) {
    if (q.size() != static_cast<Eigen::Index>(model_.dof()) || !model_.within_limits(q, 1e-6)) {
      result.why = "path has a waypoint outside the joint limits or of the wrong size";
      return result;
    }
  }
  const double gap = model_.delta(q_true_, path.q.front()).cwiseAbs().maxCoeff();
  if (gap > kStartTolerance) {
    std::ostringstream why;
    why << "path starts " << gap << " rad away from the arm's joints";
    result.why = why.str();
    return result;
  }
  const double t0 = t_s_;
  // The arm is at each sample's joints and time while its callback runs (a simulated
  // camera renders from there).
  const double duration = path.duration_s();
  const bool has_end = duration > 0.0 || path.q.size() > 1;
  auto emit = [&](const arm::JointVector& q, double t, bool stopped) {
    q_true_ = q;
    t_s_ = t0 + t;
    if (!on_sample) return;
    ArmSample s = sample_at(q, t0 + t);
    s.stopped = stopped;
    on_sample(s);
    ++result.samples;
  };
  emit(path.q.front(), 0.0, !has_end);
  if (frame_period_s > 0.0) {
    for (double t = frame_period_s; t < duration - 1e-9; t += frame_period_s)
      emit(arm::sample_path(model_, path, t), t, false);
  }
  q_true_ = path.q.back();
  t_s_ = t0 + duration;
  if (has_end) emit(q_true_, duration, true);
  result.ok = true;
  result.duration_s = duration;
  return result;
}

}  // namespace activemap::hw
