#pragma once
// The simulated arm's joint readings while the hand moves: known joints where the hand went
// to executed joints, else the joints that follow the hand (IK seeded from the previous
// joints, in steps of at most 2 cm / 0.1 rad of hand motion, so that they stay on one
// branch). When IK fails the previous joints are kept (logged once). Continuous joints
// are unwrapped along the motion (the short way from the previous reading), so that the
// readings never jump by 2 pi.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"

namespace activemap::hw::grasp {

class JointFollower {
 public:
  JointFollower(const arm::ArmModel& model, const arm::JointVector& q0)
      : model_(model), ik_(model, ik_options()), q_(q0), T_world_ee_(model.T_world_ee(q0)) {}

  const arm::JointVector& q() const { return q_; }
  // FK of q(), m / rad.
  const slam::Isometry3& T_world_ee() const { return T_world_ee_; }

  // The joints are known (executed joints).
  void set(const arm::JointVector& q) {
    q_ = q_ + model_.delta(q_, q);
    T_world_ee_ = model_.T_world_ee(q_);
  }
  // The hand is put at T_world_ee (no motion to follow): any joints that reach it, the
  // closest to the current ones; false (joints kept) when none.
  bool place(const slam::Isometry3& T_world_ee) {
    ik_.set_options(fallback_options());
    const arm::IkResult r = ik_.solve_base_ee(model_.T_world_base().inverse() * T_world_ee, q_);
    ik_.set_options(ik_options());
    if (r.ok) set(r.q);
    return r.ok;
  }
  // The hand went to T_world_ee (a Cartesian motion): the joints follow it.
  void follow(const slam::Isometry3& T_world_ee) {
    const slam::Isometry3 from = T_world_ee_;
    const double dist = (T_world_ee.translation() - from.translation()).norm();
    const double angle = arm::rotation_error_rad(from, T_world_ee);
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(dist / kStepM, angle / kStepRad))));
    const Eigen::Quaterniond r0(from.linear()), r1(T_world_ee.linear());
    for (int i = 1; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      slam::Isometry3 T = slam::Isometry3::Identity();
      T.linear() = r0.slerp(s, r1).toRotationMatrix();
      T.translation() = (1.0 - s) * from.translation() + s * T_world_ee.translation();
      const slam::Isometry3 T_base_ee = model_.T_world_base().inverse() * T;
      arm::IkResult r = ik_.solve_base_ee(T_base_ee, q_);
      if (!r.ok) {  // near a singularity: longer, with restarts, but only a nearby answer
        ik_.set_options(fallback_options());
        r = ik_.solve_base_ee(T_base_ee, q_);
        ik_.set_options(ik_options());
        const double jump = r.ok ? model_.delta(q_, r.q).cwiseAbs().maxCoeff() : 0.0;
        if (jump > kMaxJumpRad) {
          r.ok = false;
          r.why = "the nearest joint solution is " + std::to_string(jump) + " rad away (another branch)";
        }
      }
      if (!r.ok) {
        if (!warned_)
          std::fprintf(stderr, "simulated arm: the joints cannot follow the hand (%s); the readings keep the last joints\n",
                       r.why.c_str());
        warned_ = true;
        return;
      }
      set(r.q);
    }
  }

 private:
  static constexpr double kStepM = 0.02, kStepRad = 0.1, kMaxJumpRad = 0.3;
  static arm::IkOptions ik_options() {
    arm::IkOptions o;
    o.random_restarts = 0;  // from the previous joints only: no jump to another branch
    return o;
  }
  static arm::IkOptions fallback_options() {
    arm::IkOptions o;
    o.random_restarts = 8;
    o.max_solutions = 4;
    o.max_iterations = 1000;
    return o;
  }

  const arm::ArmModel& model_;
  arm::InverseKinematics ik_;
  arm::JointVector q_;
  slam::Isometry3 T_world_ee_;
  bool warned_ = false;
};

}  // namespace activemap::hw::grasp
