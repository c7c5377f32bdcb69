#pragma once
// The simulator's hw::Manipulator (issue 8's execution, behind the interface of issue 14):
// a physics::GraspWorld of the scene's true objects (true shapes, masses; one friction;
// with hollow_cups every true cup a hollow cup, for placement), the MICO gripper's palm and
// force-limited finger pads from its URDF geometry. Planned joints are executed with the
// arm's joint noise (seeded Gaussian per joint, the scene's encoder sigma unless given) and
// the hand goes to FK of the noisy joints; the carry's hand poses are followed as planned.
// The joint readings (reading()) follow the hand at every moment: the noisy executed joints
// where the hand went to planned joints, IK seeded from the previous joints along the
// Cartesian motions between them (hw/src/grasp/joint_follower.hpp).
// The map the sessions start from is matched to the true objects once, at construction
// (map_scene_match.hpp): that is how a grasp of a map object finds its body. Truth stays on
// this side: the sessions see only hw::Manipulator; the commands read the match and the
// world from here to judge and name what happened (sim_place_check.hpp).
// Throws std::invalid_argument on bad physics input (a scene object of size or mass <= 0),
// arm::ArmError on an arm model without the gripper's links.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/manipulator.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/physics/grasp_world.hpp"

namespace activemap::hw::grasp {

struct SimManipulatorOptions {
  double finger_force_n = 20.0;   // the motor force limit per finger, N
  double object_friction = 0.6;   // the scenes give none: one value for every object
  double joint_noise_rad = -1.0;  // execution noise per joint (sigma); < 0: the scene's encoder noise
  double match_gate_m = 0.10;     // map object -> true object, centre distance in x-y, m
  uint64_t seed = 1;              // the joint noise
  bool hollow_cups = false;       // every true cup a hollow cup (placement into cups)
  double frame_dt_s = 1.0 / 15.0; // a frame every this many simulated seconds (with a frame sink)
  // true: the hand starts at FK(home) and a grasp goes from where the hand is to the
  // pre-grasp along PlannedGrasp::approach, in joint space (frame-long pieces of hand motion
  // to FK of the path's joints, the last the noisy pre-grasp); false: the hand starts 5 cm
  // behind FK(home) and is put at the pre-grasp (the results of issue 8 / 14).
  bool follow_approach = false;
};

// Called with the world and the pads' far end (end-effector z, m) once per frame.
using GraspWorldFrameSink = std::function<void(const physics::GraspWorld& world, double pad_front_z_m)>;

class FramedMotion;
class NoisyExecution;
class JointFollower;

class SimManipulator final : public Manipulator {
 public:
  // `scene` and `model` must outlive it; `map` is the map the sessions will start from.
  SimManipulator(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map,
                 SimManipulatorOptions options = {});
  ~SimManipulator() override;
  SimManipulator(const SimManipulator&) = delete;
  SimManipulator& operator=(const SimManipulator&) = delete;

  // From now on a frame after every piece of motion (frame_dt_s long), and one at once.
  void set_frame_sink(GraspWorldFrameSink sink);

  Result<GraspReport> grasp(const slam::MapObject& target, const PlannedGrasp& grasp,
                            const GraspMotion& motion) override;
  Status move_hand(const std::vector<slam::Isometry3>& T_world_ee, double speed_mps) override;
  Status move_to(const arm::JointVector& q, double speed_mps) override;
  Status raise_hand(double height_m, double speed_mps) override;
  Status open_gripper(double duration_s) override;
  Status put_away() override;
  Status wait(double duration_s) override;
  double time_s() const override;
  // The joints the arm reads now (the noisy executed joints, or those following the hand),
  // FK of them, the finger gap and the pads' far end; valid inside the frame sink too.
  ArmReading reading() const override;

  // Truth, for evaluation and reports only.
  const sim::Scene& scene() const { return scene_; }
  const physics::GraspWorld& world() const { return *world_; }
  // The true object (index into scene().objects) that a map object of the starting map
  // stands for, -1: none within the gate (or an id that map did not have).
  int true_index(int map_id) const;
  const SimManipulatorOptions& options() const { return options_; }

 private:
  const sim::Scene& scene_;
  const arm::ArmModel& model_;
  SimManipulatorOptions options_;
  std::unique_ptr<physics::GraspWorld> world_;
  std::unique_ptr<FramedMotion> motion_;
  std::unique_ptr<NoisyExecution> executed_;
  std::unique_ptr<JointFollower> joints_;
  std::vector<int> map_ids_, true_of_map_;  // the starting map's ids and their true objects
  int held_ = -1;                           // the true object in the hand after a grasp that holds
};

}  // namespace activemap::hw::grasp
