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
  struct Executed {
    arm::JointVector q;  // the joints reached, rad
    slam::Isometry3 T_world_ee = slam::Isometry3::Identity();  // FK of q
  };
  Executed operator()(const arm::JointVector& q) {
    Executed e{q};
    for (Eigen::Index i = 0; i < e.q.size(); ++i) e.q[i] += sigma_ * noise_(rng_);
    e.T_world_ee = model_.T_world_ee(e.q);
    return e;
  }

 private:
  const arm::ArmModel& model_;
  double sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace activemap::hw::grasp
