#pragma once
// Candidate camera views for next-best-view planning (SPEC section 4): camera positions on
// spherical caps around a target point (radius 0.30-0.60 m, elevation 20-85 deg above the
// target's horizontal plane, azimuth every 24 deg), optical axis at the target, image kept
// upright (slam::camera_look_at); kept when IK reaches them within the joint limits and
// the arm is free of collision there. Returned with their joint solutions.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"

namespace activemap::hw::arm {

struct ViewSamplingOptions {
  // Grid sampling: every radius x elevation ring x azimuth step (each ring's azimuth phase
  // drawn from `seed`).
  std::vector<double> radii_m{0.30, 0.40, 0.50, 0.60};
  double elevation_min_deg = 20.0;
  double elevation_max_deg = 85.0;
  int elevation_steps = 5;
  double azimuth_step_deg = 24.0;
  // Random sampling instead: `random_samples` positions uniform in radius, elevation and
  // azimuth over [min(radii), max(radii)] x [elevation range] x [0, 360).
  bool random = false;
  int random_samples = 300;
  uint64_t seed = 11;
  size_t max_views = 0;  // stop once this many views are kept (0: no limit)
  // IK restarts per view (the IK object's own setting is restored afterwards). Most
  // unreachable samples cost all restarts; 4 find the same views as 64 on the MICO.
  int ik_restarts = 4;
  ReachTolerance reach;  // reachability check of every kept view
  // Skip IK for samples the wrist bound (wrist_reach.hpp) proves unreachable; false: IK on
  // every sample (the reference: the same views, slower).
  bool wrist_prefilter = true;
};

struct CandidateView {
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();
  JointVector q;                 // joint solution, rad
  Eigen::Vector3d target{0, 0, 0};  // the point the optical axis goes through (world)
  double radius_m = 0.0, elevation_rad = 0.0, azimuth_rad = 0.0;
  double joint_distance = 0.0;   // from the seed joints, rad
};

struct CandidateStats {
  int sampled = 0;
  int unreachable = 0;  // no IK solution within limits
  int colliding = 0;    // reachable, but the arm hits the desk, an object or itself
  int kept = 0;
};

// Views around target_world (m). IK is seeded from `seed` (the current joints) with the
// IK object's restarts. `collision` holds the desk and the obstacles (set_scene).
std::vector<CandidateView> sample_candidate_views(InverseKinematics& ik, const ArmCollision& collision,
                                                  const Eigen::Vector3d& target_world, const JointVector& seed,
                                                  const ViewSamplingOptions& options = {},
                                                  CandidateStats* stats = nullptr);

}  // namespace activemap::hw::arm
