#pragma once
// The grasp contact world (issue 8): a Bullet world of its own (not physics::World) with
// the desk as a static slab, the scene's true objects as dynamic boxes / cylinders (true
// size, mass, friction), and the two-finger gripper as physical bodies: the palm a
// kinematic box driven along the planned end-effector poses (the rest of the arm is
// kinematic and checked for collision by the planner), each finger pad a dynamic box on a
// prismatic joint (btSliderConstraint) along the closing axis, driven by a motor with a
// force limit. Units: metres, kilograms, seconds, newtons; world frame z up, gravity -z.
// Gripper frame = the arm's end-effector frame: z approach axis, fingers close along x,
// origin at the fingertip plane.
// Bullet stays behind this header.
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/objects/object_shape.hpp"

namespace activemap::physics {

struct GraspObject {
  std::string name;
  slam::ObjectShape shape = slam::ObjectShape::cuboid;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();  // the solid's centre
  Eigen::Vector3d size{0.05, 0.05, 0.05};  // full extents, m (cylinder: d, d, h along its z)
  double mass_kg = 0.1;
  double friction = 0.6;
  // A cylinder only: a hollow cup open at the top (a bottom disc and wall segments, 6 mm
  // walls, 8 mm bottom; physics/src/hollow_cup_shape), so that objects dropped in stay in.
  bool hollow = false;
};

struct GripperBodies {  // all in the end-effector frame, m
  double max_opening_m = 0.12;     // between the pads' inner faces, open
  double pad_thickness_m = 0.012;  // along x
  double pad_width_m = 0.022;      // along y
  double pad_length_m = 0.038;     // along z
  double pad_centre_y_m = 0.0;
  double pad_front_z_m = 0.0;      // the pads' far end
  Eigen::Vector3d palm_min{-0.054, -0.031, -0.16};
  Eigen::Vector3d palm_max{0.054, 0.031, -0.04};
  // Optional narrower slab at the palm's face (z from palm_face_min.z to palm_max.z): the
  // palm is then a compound of it and the box above it. Unset when palm_face_min.z >= palm_max.z.
  Eigen::Vector3d palm_face_min{0, 0, 0};
  Eigen::Vector3d palm_face_max{0, 0, 0};
  double finger_force_n = 20.0;    // motor force limit per finger
  double finger_speed_mps = 0.04;  // closing / opening speed per finger
  double finger_mass_kg = 0.1;     // pads lighter than this let squeezed objects jitter out
  double pad_friction = 1.0;
};

struct GraspWorldOptions {
  double time_step_s = 1.0 / 500.0;  // 1/240 s lets a held object creep a few mm more
  int solver_iterations = 50;
  double gravity_mps2 = 9.81;
  double desk_friction = 0.5;
  double collision_margin_m = 0.001;
  double settle_s = 0.3;            // objects settle this long after the world is built
};

class GraspWorld {
 public:
  // Throws std::invalid_argument on a bad object (non-finite pose, size <= 0, mass <= 0,
  // unknown shape) or bad gripper dimensions. The gripper starts open at T_world_ee.
  GraspWorld(double desk_z, const std::vector<GraspObject>& objects, const GripperBodies& gripper,
             const Eigen::Isometry3d& T_world_ee, const GraspWorldOptions& options = {});
  ~GraspWorld();
  GraspWorld(const GraspWorld&) = delete;
  GraspWorld& operator=(const GraspWorld&) = delete;

  size_t object_count() const;
  const GraspObject& object(size_t i) const;
  bool present(size_t i) const;
  Eigen::Isometry3d object_pose(size_t i) const;
  double lowest_z(size_t i) const;        // the solid's lowest point, m
  void remove_object(size_t i);           // taken out of the world (e.g. after a pick)
  void set_object_pose(size_t i, const Eigen::Isometry3d& T_world_object);  // at rest

  // The palm moves in a straight line (slerp of the rotation) at speed_mps; the world
  // steps on the way. The fingers keep their motor command.
  void move_ee(const Eigen::Isometry3d& T_world_ee, double speed_mps = 0.05);
  // Puts the open gripper at T_world_ee (nothing held; the way there is the planner's).
  void teleport_ee(const Eigen::Isometry3d& T_world_ee);
  Eigen::Isometry3d ee_pose() const;
  // Fingers close (or open) at their speed under the force limit for duration_s, then
  // keep pushing (holding) until the next command.
  void close_fingers(double duration_s = 1.5);
  // How far the fingers open (the pre-shape), m, clamped to (0, max_opening_m]; the open
  // motor stops there. Starts at max_opening_m.
  void set_open_gap(double gap_m);
  // Moves the pads along the approach axis: their far end at ee z = pad_front_z_m (a
  // pre-shaped MICO finger's tip curls forward as it closes). Call before teleport_ee.
  void set_pad_front(double pad_front_z_m);
  void open_fingers(double duration_s = 1.5);
  void wait(double duration_s);
  double finger_gap_m() const;            // between the pads' inner faces
  // True when object i touches both pads and its centre lies between them.
  bool between_fingers(size_t i) const;
  double time_s() const;
  double desk_z() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The grasp of issue 8 on object `target`: the open gripper at the pre-grasp, down to the
// grasp, fingers close, lift to the lift pose, hold. Success: the object's lowest point is
// at least min_lift_m above the desk and it is still between the fingers.
struct GraspTrialPoses {
  Eigen::Isometry3d T_world_ee_pregrasp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_ee_grasp = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_ee_lift = Eigen::Isometry3d::Identity();
  double open_gap_m = 0.0;  // the fingers' pre-shaped opening (0: fully open)
  std::optional<double> pad_front_z_m;  // the pads' far end (ee z) for this grasp; unset: the gripper's
};
struct GraspTrialOptions {
  double approach_speed_mps = 0.05;
  double close_s = 1.5;
  double hold_s = 2.0;
  double min_lift_m = 0.08;
};
struct GraspTrialResult {
  bool success = false;
  std::string why;            // when !success
  double lift_m = 0.0;        // the object's lowest point above the desk at the end, m
  bool between_fingers = false;
  double finger_gap_m = 0.0;  // at the end
};
GraspTrialResult run_grasp_trial(GraspWorld& world, size_t target, const GraspTrialPoses& poses,
                                 const GraspTrialOptions& options = {});

}  // namespace activemap::physics
