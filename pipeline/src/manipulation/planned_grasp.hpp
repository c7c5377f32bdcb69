#pragma once
// A grasp planner's candidate as the manipulator executes it: its joints and finger shape.
#include "activemap/hw/grasp/grasp_planner.hpp"
#include "activemap/hw/manipulator.hpp"

namespace activemap::pipeline::manipulation {

inline hw::PlannedGrasp planned_grasp(const hw::grasp::GraspCandidate& c) {
  hw::PlannedGrasp g;
  g.approach = c.approach;
  g.q_pregrasp = c.q_pregrasp;
  g.q_grasp = c.q_grasp;
  g.q_lift = c.q_lift;
  g.open_gap_m = c.open_gap_m;
  // Pre-shaped, the fingertips curl forward: the pads go where those tips are.
  g.pad_front_z_m = c.pad_front_z_m;
  return g;
}

}  // namespace activemap::pipeline::manipulation
