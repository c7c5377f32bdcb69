#pragma once
// Where the hand really goes when the arm executes planned joints: each joint off by
// Gaussian encoder noise (sigma rad, seeded), forward kinematics of the noisy joints.
#include <cstdint>
#include <random>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::grasp {

class NoisyExecution {
 public:
  NoisyExecution(const arm::ArmModel& model, double sigma_rad, uint64_t seed)
      : model_(model), sigma_(sigma_rad), rng_(seed) {}
  slam::Isometry3 operator()(const arm::JointVector& q) {
    arm::JointVector n = q;
    for (Eigen::Index i = 0; i < n.size(); ++i) n[i] += sigma_ * noise_(rng_);
    return model_.T_world_ee(n);
  }

 private:
  const arm::ArmModel& model_;
  double sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace activemap::hw::grasp
