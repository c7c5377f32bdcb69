#pragma once
// The simulated arm: moves exactly along planned joint paths (the true joints), and
// reports joint readings with Gaussian encoder noise (seeded std::mt19937_64, one draw per
// joint per reading); the camera pose it reports is FK of those noisy joints, the odometry
// prior for tracking. Renders nothing: frames along a path go through the callback (while
// it runs, true_joints() and time_s() are the sample's). The truth accessors below are the
// simulator's own: the pipeline sees the arm only as hw::Arm.
#include <cstdint>
#include <random>

#include "activemap/hw/arm.hpp"

namespace activemap::hw {

class SimArm : public Arm {
 public:
  // `model` must outlive the arm. start: the true joints (within limits, else ArmError).
  SimArm(const arm::ArmModel& model, const arm::JointVector& start, double encoder_noise_rad, uint64_t seed);

  const arm::ArmModel& model() const override { return model_; }
  ArmSample read() override;
  ExecuteResult execute(const arm::JointPath& path, const ArmSampleCallback& on_sample = {},
                        double frame_period_s = 0.0) override;
  double joint_sigma_rad() const override { return noise_rad_; }

  // Simulation only.
  const arm::JointVector& true_joints() const { return q_true_; }
  slam::Isometry3 true_T_world_camera() const { return model_.T_world_camera(q_true_); }
  void teleport(const arm::JointVector& q);  // sets the true joints (within limits)
  double time_s() const { return t_s_; }
  double encoder_noise_rad() const { return noise_rad_; }
  // A path may start this far from the true joints (max abs per joint), rad.
  static constexpr double kStartTolerance = 0.01;

 private:
  ArmSample sample_at(const arm::JointVector& q_true, double t_s);

  const arm::ArmModel& model_;
  arm::JointVector q_true_;
  double noise_rad_;
  std::mt19937_64 rng_;
  double t_s_ = 0.0;
};

}  // namespace activemap::hw
