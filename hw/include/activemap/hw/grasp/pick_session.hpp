#pragma once
// Picking every object of a map on the simulated desk (issue 8): one object at a time,
// the pending one whose best feasible grasp scores highest (or in map order), the grasp
// planner working from the current map (the arm at home); the
// planned grasp runs in the physics grasp world built from the scene's true objects (true
// shapes, masses, friction), with the planned joints perturbed by the arm's joint noise
// (seeded) and the hand at FK of those joints. After each pick the map and the world are
// updated: a picked object leaves both (it is put away); after a failed pick the world
// keeps wherever the physics left every object, and the map keeps its object.
// Map objects are matched to the scene's true objects by the nearest footprint centre
// within a gate (each true object once).
#include <cstdint>
#include <string>
#include <vector>

#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/grasp/map_scene_match.hpp"
#include "activemap/hw/grasp/scene_grasp_world.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/physics/grasp_world.hpp"

namespace activemap::hw::grasp {

struct PickOptions {
  GraspPlannerOptions planner;
  physics::GraspTrialOptions trial;
  double finger_force_n = 20.0;     // the motor force limit per finger, N
  double object_friction = 0.6;     // the scenes give none: one value for every object
  double joint_noise_rad = -1.0;    // execution noise per joint (sigma); < 0: the scene's encoder noise
  double match_gate_m = 0.10;       // map object -> true object, centre distance in x-y, m
  uint64_t seed = 1;                // joint noise
  // Pick order: true - always the pending object with the best-scored feasible grasp next
  // (the most accessible first; picks free the cluttered ones, which are planned again);
  // false - map order.
  bool best_first = true;
  double replan_radius_m = 0.25;    // after a pick, objects this near it are planned again (x-y, m)
};

struct PickAttempt {
  int map_id = -1;
  std::string map_class;
  int true_index = -1;               // into scene.objects, -1: no true object within the gate
  std::string true_name;
  bool planned = false;
  bool success = false;
  std::string why;                   // planner's or physics' reason when !success
  GraspKind kind = GraspKind::kTopPinch;
  double score = 0.0;
  double lift_m = 0.0;               // the true object's lowest point above the desk after the hold
};

struct PickRun {
  std::vector<PickAttempt> attempts;  // one per map object, in the order tried (those no grasp was found for last)
  slam::ObjectMap map_after;          // picked objects removed
};

// Throws arm::ArmError on a bad arm model, std::invalid_argument on bad physics input.
PickRun pick_all(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map,
                 const PickOptions& options = {});

}  // namespace activemap::hw::grasp
