#pragma once
// Inverse kinematics of a full 6-DoF pose (end effector or wrist camera) with joint limits:
// KDL's Levenberg-Marquardt solver (ChainIkSolverPos_LMA) from the seed, then from seeded
// random restarts; each converged answer is brought into the limits (continuous joints
// wrapped, revolute joints shifted by 2 pi) or rejected; the answer closest to the seed
// (joint-space distance, continuous joints the short way) wins.
// Not thread-safe (the KDL solver has state): one InverseKinematics per thread.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "activemap/hw/arm/arm_model.hpp"

namespace activemap::hw::arm {

struct IkOptions {
  int random_restarts = 16;     // attempts after the one from the seed
  int max_solutions = 1;        // stop restarting once this many answers are found
  int max_iterations = 150;     // LMA iterations per attempt
  double position_tolerance_m = 2e-4;        // accepted residual, m
  double orientation_tolerance_rad = 3.5e-4;  // accepted residual, rad (0.02 deg)
  uint64_t seed = 1;            // the restarts' joint vectors (the same target and seed
                                // joints always give the same answer)
};

struct IkResult {
  bool ok = false;
  JointVector q;                // the answer (within limits, continuous joints wrapped)
  double position_error_m = std::numeric_limits<double>::infinity();   // of q
  double orientation_error_rad = std::numeric_limits<double>::infinity();
  int attempts = 0;             // LMA runs
  int solutions = 0;            // answers found among them
  std::string why;              // when !ok: what went wrong, for a person
};

// What "reachable" means for a camera pose: some joints within the limits put the camera
// within these of it.
struct ReachTolerance {
  double position_m = 0.002;                       // 2 mm
  double orientation_rad = 0.5 * 3.14159265358979323846 / 180.0;  // 0.5 deg
};

// True when q is within the joint limits and FK(q) is within `tol` of T_world_camera.
bool camera_pose_reached(const ArmModel& model, const JointVector& q, const slam::Isometry3& T_world_camera,
                         const ReachTolerance& tol = {});

class InverseKinematics {
 public:
  // `model` must outlive this object.
  explicit InverseKinematics(const ArmModel& model, IkOptions options = {});
  ~InverseKinematics();
  InverseKinematics(InverseKinematics&&) noexcept;
  InverseKinematics& operator=(InverseKinematics&&) = delete;

  // Joints placing the end effector at T_base_ee (base frame).
  IkResult solve_base_ee(const slam::Isometry3& T_base_ee, const JointVector& seed);
  // Joints placing the wrist camera at T_world_camera (world frame, OpenCV axes).
  IkResult solve_world_camera(const slam::Isometry3& T_world_camera, const JointVector& seed);

  // IK, then the reachability check of the answer (ok false when it fails the check).
  IkResult reach_camera_pose(const slam::Isometry3& T_world_camera, const JointVector& seed,
                             const ReachTolerance& tol = {});

  const IkOptions& options() const { return options_; }
  void set_options(const IkOptions& o) { options_ = o; }
  const ArmModel& model() const { return model_; }

 private:
  struct Solver;
  const ArmModel& model_;
  IkOptions options_;
  std::unique_ptr<Solver> solver_;
};

// Sets the solver's number of random restarts for the scope of this object and restores
// the previous options when it goes out of scope (also on exceptions).
class ScopedIkRestarts {
 public:
  ScopedIkRestarts(InverseKinematics& ik, int random_restarts) : ik_(ik), saved_(ik.options()) {
    IkOptions o = saved_;
    o.random_restarts = random_restarts;
    ik_.set_options(o);
  }
  ~ScopedIkRestarts() { ik_.set_options(saved_); }
  ScopedIkRestarts(const ScopedIkRestarts&) = delete;
  ScopedIkRestarts& operator=(const ScopedIkRestarts&) = delete;

 private:
  InverseKinematics& ik_;
  IkOptions saved_;
};

}  // namespace activemap::hw::arm
