#pragma once
// Grasps from a map object (issue 8). Candidates:
//   cuboid   - a top pinch across its narrower horizontal side, at its centre (the two
//              ways round the approach axis; a square footprint, sides within 1 cm, both);
//   cylinder - a top pinch across the diameter (8 closing directions), and a side grasp
//              at 60 % of its height (the approach axis horizontal, 5 azimuths facing the
//              arm's base; then also pitched 25 deg down, and at 80 % of the height), both
//              only when the diameter fits the gripper.
// Top pinches come straight down and also leaning (up to 75 deg from vertical, mostly
// outward from the arm's base, a box's also square to its closing axis, scored lower),
// first 3.5 cm deep, then 2.5 cm (leaning on objects 8 cm tall or more, also 1.5 cm).
// Every candidate has a pre-grasp 10 cm back along its approach axis (above the object
// for a top pinch) and a lift pose 10 cm above the grasp. It is feasible when IK reaches
// the grasp, the pre-grasp and the lift poses within the joint limits (the straight lines
// between them step by step from the grasp, or else from the pre-grasp down), the arm
// (links, pre-shaped fingers, camera) is free of the desk and the other objects at every
// pose and every 1 cm on the straight approach and lift, the hand and the finger links
// stay 3 mm off the target itself on the approach and at the grasp, and a joint path from
// the start joints to the pre-grasp is free (straight in joint space, or through a pose
// above the pre-grasp; the target counts as an obstacle there). Candidates are scored by
// the clearance of the fingers from the neighbours and the opening margin, less for lean,
// a tilted pinch and side grasps; checked best first, the first feasible one wins.
// Objects wider than the gripper, and objects with no feasible candidate, get a reason a
// person can read.
// Not thread-safe (owns an IK solver): one planner per thread.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/joint_path.hpp"
#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

enum class GraspKind { kTopPinch, kSide };
const char* grasp_kind_name(GraspKind k);

struct GraspPlannerOptions {
  double pregrasp_m = 0.10;          // pre-grasp distance back along the approach axis, m
  double lift_m = 0.10;              // lift above the grasp, m
  double min_margin_m = 0.008;       // the open gripper must exceed the object by this per side, m
  double grip_depth_m = 0.025;       // top pinch: the fingertips this far below the object's top, m (after deep_grip_depth_m)
  double deep_grip_depth_m = 0.035;  // top pinches are first tried this deep (0: not), m
  double shallow_grip_depth_m = 0.015;   // leaning top pinches also this deep, m (0: not)
  double shallow_grip_min_tilt_deg = 40.0;  // ... from this lean on
  double shallow_grip_min_height_m = 0.08;  // ... on objects this tall (a small block slips from a shallow grip)
  double square_tolerance_m = 0.01;  // a box's sides closer than this are both "the narrower", m
  double min_tip_above_desk_m = 0.015;  // the fingertip plane stays this far above the desk, m
  double side_height_fraction = 0.6;  // side grasp at this fraction of the cylinder's height
  std::vector<double> side_extra_height_fractions{0.8};  // ... and, scored the same but tried after, these
  // Side grasps level and pitched down by these (the wrist higher; scored lower by the tilt
  // penalty): far from the base a level hand brings the forearm down onto low neighbours.
  std::vector<double> side_pitches_deg{0.0, 25.0};
  int top_cylinder_directions = 8;   // closing directions of a cylinder top pinch (over 180 deg)
  // Top pinches also leaning: the MICO reaches few straight-down poses far from its base.
  // The approach leans by each tilt towards each lean azimuth (about the base-to-object
  // direction: 0 = the hand leaning outward, away from the base).
  std::vector<double> top_tilts_deg{0.0, 20.0, 40.0, 60.0, 75.0};
  std::vector<double> lean_azimuths_deg{0.0, 45.0, -45.0, 90.0, -90.0};
  double max_pinch_incline_deg = 30.0;  // a box's pinch axis may leave the horizontal by this
  double tilt_penalty_per_45deg = 0.15;  // subtracted from the score per 45 deg of tilt
  double incline_penalty_per_10deg = 0.1;  // ... and per 10 deg of the closing axis off horizontal (pads on
                                           // vertical faces slip when inclined)
  std::vector<double> side_azimuths_deg{0.0, -30.0, 30.0, -60.0, 60.0};  // about the base-to-object direction
  double straight_step_m = 0.01;     // approach and lift checked this often, m
  int straight_max_subdivision = 8;
  // When the straight joint path from the start to the pre-grasp collides: through a pose
  // this far (m) straight above the pre-grasp.
  std::vector<double> via_heights_m{0.10, 0.20};  // a step IK misses from its seed is retried in up to this many pieces
  double max_step_joint_jump_rad = 0.35;  // a joint step above this on a straight line is an IK branch change
  double clearance_cap_m = 0.05;     // clearances beyond this score the same, m
  double margin_cap_m = 0.03;        // opening margins beyond this score the same, m
  double clearance_weight = 0.5;     // score = w_c * min(c, cap)/cap + w_m * min(m, cap)/cap
  double margin_weight = 0.5;
  double side_penalty = 0.1;         // subtracted from side grasps (top pinches are steadier)
  int ik_restarts = 32;
  int ik_max_iterations = 150;       // LMA iterations per attempt
  double ik_position_tolerance_m = 0.002;       // a grasp needs 2 mm ...
  // ... and 2 deg, not the camera's 0.2 mm / 0.02 deg (1 deg missed tall objects' pre-grasps
  // at the top of the workspace by 0.01 deg; the executed hand is FK of the joints found)
  double ik_orientation_tolerance_rad = 0.035;
  double target_margin_m = 0.003;    // the hand, camera and finger links keep this off the target
  // Pre-shaped openings (m) besides the full one: a grasp opens the fingers to the smallest
  // that exceeds the object by min_margin_m per side (open fingers span 21 cm at their tips).
  std::vector<double> preshape_openings_m{0.10, 0.085, 0.07};
};

struct GraspCandidate {
  GraspKind kind = GraspKind::kTopPinch;
  slam::Isometry3 T_world_ee_pregrasp = slam::Isometry3::Identity();
  slam::Isometry3 T_world_ee_grasp = slam::Isometry3::Identity();
  slam::Isometry3 T_world_ee_lift = slam::Isometry3::Identity();
  double width_m = 0.0;              // the object's extent across the fingers, m
  double margin_m = 0.0;             // (max opening - width) / 2, m
  double clearance_m = 0.0;          // open fingers to the nearest neighbour, m (capped at 1 m)
  double tilt_rad = 0.0;             // top pinch: lean of the approach axis from vertical; side grasp: its pitch down
  double open_gap_m = 0.0;           // the fingers' pre-shaped opening for this grasp, m
  int preshape = 0;                  // index of that opening (0: fully open)
  double pad_front_z_m = 0.0;        // ee z of the pre-shaped fingertips (they curl forward as they close)
  double score = 0.0;
  bool feasible = false;
  std::string why;                   // when !feasible
  arm::JointVector q_pregrasp, q_grasp, q_lift;  // rad, when feasible
  arm::JointPath approach;           // start -> pre-grasp (joint path), when feasible
};

struct GraspPlan {
  bool ok = false;
  std::string why;                   // when !ok: the object is too wide, or every candidate's reason
  int best = -1;                     // index into candidates
  std::vector<GraspCandidate> candidates;
  const GraspCandidate& chosen() const { return candidates.at(static_cast<size_t>(best)); }
};

class GraspPlanner {
 public:
  // `model` must outlive the planner.
  GraspPlanner(const arm::ArmModel& model, const GripperGeometry& gripper, GraspPlannerOptions options = {},
               arm::ArmCollisionOptions collision_options = {});
  ~GraspPlanner();

  // Grasps for map.objects[target] (the rest are neighbours and obstacles) from the
  // joints q_start. Throws std::out_of_range on a bad index. With `accept`, a feasible
  // candidate is chosen only when accept(candidate) also says yes (e.g. it can be placed);
  // accept may set the candidate's why when it says no.
  GraspPlan plan(const slam::ObjectMap& map, size_t target, const arm::JointVector& q_start,
                 const std::function<bool(GraspCandidate&)>& accept = {});

  const GripperGeometry& gripper() const { return gripper_; }
  const GraspPlannerOptions& options() const { return options_; }

  // The candidate poses alone (no IK, no collision): exposed for tests and reports.
  std::vector<GraspCandidate> candidate_poses(const slam::MapObject& object, double desk_z) const;
  // The smallest pre-shape leaving min_margin_m per side around `width_m` (0: fully open).
  int preshape_for(double width_m) const;

 private:
  void check_candidate(GraspCandidate& c, const arm::JointVector& q_start);
  // IK from seed, the reach check and the collision check; false with why.
  bool reach_free(const slam::Isometry3& T_world_ee, const arm::JointVector& seed, const arm::ArmCollision& coll,
                  arm::JointVector* q, std::string* why);
  // One step of a straight line: IK seeded by q_from, collision, target and jump checks.
  // `coll` null: against the desk and the neighbours.
  bool straight_step(const slam::Isometry3& T, const arm::JointVector& q_from, bool check_target,
                     arm::JointVector* q_to, std::string* why, const arm::ArmCollision* coll = nullptr);
  bool straight_free(const slam::Isometry3& from, const slam::Isometry3& to, const arm::JointVector& q_from,
                     bool check_target, arm::JointVector* q_to, std::string* why,
                     const arm::ArmCollision* coll = nullptr);
  // The pre-grasp check, the lift and the joint path for a candidate whose grasp (q_grasp)
  // and pre-grasp (q_pre) joints are found; sets c feasible, or c.why.
  bool finish_candidate(GraspCandidate& c, const arm::JointVector& q_start, const arm::JointVector& q_grasp,
                        const arm::JointVector& q_pre);
  // A collision-free joint path from q_start to q_pre: straight in joint space, or through
  // a pose straight above the pre-grasp (via_heights_m).
  bool joint_path_to(const arm::JointVector& q_start, const arm::JointVector& q_pre,
                     const slam::Isometry3& T_world_ee_pregrasp, arm::JointPath* path, std::string* why);

  const arm::ArmModel& model_;
  GripperGeometry gripper_;
  GraspPlannerOptions options_;
  arm::InverseKinematics ik_;
  // Per pre-shaped opening (0: fully open): the arm with its fingers there, and its collision
  // checks against the desk and neighbours, against those and the target, and against the
  // target alone (thin margin, no desk).
  struct Preshape {
    double opening_m = 0.0;
    double finger_q = 0.0;
    GripperGeometry geometry;        // measured with the fingers there
    std::unique_ptr<arm::ArmModel> model;
    std::unique_ptr<arm::ArmCollision> without_target, with_target, target_only;
  };
  std::vector<Preshape> preshapes_;
  const Preshape* current_ = nullptr;  // of the candidate being checked
};

// Desk height from a map's table plane (z of the plane below the point (x, y)).
double desk_height_below(const slam::TablePlane& table, double x, double y);
// The collision solid of a map object.
arm::Obstacle map_obstacle(const slam::MapObject& o);
// Collision obstacles of a map's objects, all but `skip` (-1: none).
arm::CollisionScene map_collision_scene(const slam::ObjectMap& map, double desk_z, int skip);

}  // namespace activemap::hw::grasp
