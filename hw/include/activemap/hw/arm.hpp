#pragma once
// hw::Arm: what the pipeline knows of the robot arm. The simulated arm (hw::SimArm,
// hw/arm/sim_arm.hpp) implements it; a real arm driver is another implementation of the
// same interface (see docs/arm.md, "Adding a real arm"): it loads the same ArmModel from
// the URDF for kinematics, IK, collision and paths, reads its encoders in read(), and
// streams a planned JointPath to the controller in execute(). The pipeline never changes.
// Nothing here is ground truth: a reading is what the encoders say, the commanded joints
// are the trajectory the controller was given.
#include <functional>
#include <string>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"

namespace activemap::hw {

// One reading of the arm.
struct ArmSample {
  double t_s = 0.0;                  // the arm's clock, s
  arm::JointVector q;                // joint reading (encoders), rad
  arm::JointVector q_commanded;      // the setpoint the controller followed at t_s (the planned path), rad; empty: unknown
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();  // FK of q: the odometry prior
  bool stopped = false;              // execute(): the last sample, the arm at rest at the path's end
};

// Called while a path executes, e.g. to capture a camera frame at that pose. It runs
// synchronously, inside execute(), and may take long (a frame is tracked and mapped there).
using ArmSampleCallback = std::function<void(const ArmSample&)>;

struct ExecuteResult {
  bool ok = false;
  std::string why;        // when !ok
  int samples = 0;        // callback calls
  double duration_s = 0.0;
};

class Arm {
 public:
  virtual ~Arm() = default;

  // The kinematic model (URDF, limits, camera mount) this arm moves by.
  virtual const arm::ArmModel& model() const = 0;
  // The current reading (joints and the camera pose from them).
  virtual ArmSample read() = 0;
  // Moves along `path` (which must start at the current joints, within the tolerance of
  // the arm). Calls on_sample at the start, every frame_period_s of motion (0: none in
  // between) and at the end, when the arm has stopped (that sample has stopped = true).
  virtual ExecuteResult execute(const arm::JointPath& path, const ArmSampleCallback& on_sample = {},
                                double frame_period_s = 0.0) = 0;
  // The standard deviation of one joint reading, rad (the encoders' stated accuracy): the
  // covariance of the FK prior comes from it.
  virtual double joint_sigma_rad() const = 0;

  arm::JointVector joints() { return read().q; }
  slam::Isometry3 T_world_camera() { return read().T_world_camera; }
};

// The odometry prior of a reading: FK of the read joints, with the covariance J S_q J^T of
// independent joint noise of the arm's joint_sigma_rad() (at least 1e-6 rad).
slam::OdometryPrior arm_prior(const Arm& arm, const ArmSample& sample);

}  // namespace activemap::hw
