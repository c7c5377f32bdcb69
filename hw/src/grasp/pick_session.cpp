#include "activemap/hw/grasp/pick_session.hpp"

#include <algorithm>
#include <limits>

#include "noisy_execution.hpp"

namespace activemap::hw::grasp {

namespace {

// Whether some candidate of a failed plan failed on a collision (with the desk or a
// neighbour): only then can a pick elsewhere make it feasible.
bool blocked_by_neighbours(const GraspPlan& plan) {
  for (const auto& c : plan.candidates)
    if (c.why.find("collision") != std::string::npos || c.why.find("joint path") != std::string::npos) return true;
  return false;
}

}  // namespace

PickRun pick_all(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map,
                 const PickOptions& options) {
  const GripperGeometry g = gripper_geometry(model);
  GraspPlanner planner(model, g, options.planner);
  const arm::JointVector home = model.home();
  physics::GraspWorld world(scene.desk.height, grasp_objects(scene, options.object_friction),
                            gripper_bodies(g, options.finger_force_n), model.T_world_ee(home) *
                                Eigen::Translation3d(0, 0, -0.05));
  const std::vector<int> match = match_map_to_scene(map, scene, options.match_gate_m);
  const double sigma = options.joint_noise_rad >= 0.0 ? options.joint_noise_rad : scene.arm.encoder_noise_rad;
  NoisyExecution executed(model, sigma, options.seed);

  PickRun run;
  run.map_after = map;
  const size_t n = map.objects.size();
  // Plans by map object (index into `map`), made from the current map. A feasible plan
  // stays feasible when another object leaves the map (one obstacle fewer); after a pick,
  // the plans near it and the ones a collision made infeasible are made again.
  std::vector<GraspPlan> plans(n);
  std::vector<bool> planned(n, false), done(n, false);
  auto current_index = [&](size_t m) {
    size_t idx = 0;
    while (idx < run.map_after.objects.size() && run.map_after.objects[idx].id != map.objects[m].id) ++idx;
    return idx;
  };
  for (;;) {
    // The next object: in map order, or the pending one with the best feasible grasp.
    int next = -1;
    for (size_t m = 0; m < n; ++m) {
      if (done[m]) continue;
      if (!planned[m]) {
        plans[m] = planner.plan(run.map_after, current_index(m), home);
        planned[m] = true;
      }
      if (!options.best_first) {
        next = static_cast<int>(m);
        break;
      }
      if (plans[m].ok && (next < 0 || plans[m].chosen().score > plans[static_cast<size_t>(next)].chosen().score))
        next = static_cast<int>(m);
    }
    if (next < 0) {
      // Nothing left that can be grasped: the rest fail with their planner's reason.
      for (size_t m = 0; m < n; ++m) {
        if (done[m]) continue;
        done[m] = true;
        PickAttempt a;
        a.map_id = map.objects[m].id;
        a.map_class = map.objects[m].class_name;
        a.true_index = match[m];
        if (a.true_index >= 0) a.true_name = scene.objects[static_cast<size_t>(a.true_index)].name;
        a.why = plans[m].why;
        run.attempts.push_back(std::move(a));
      }
      break;
    }
    const size_t m = static_cast<size_t>(next);
    done[m] = true;
    const slam::MapObject& target = map.objects[m];
    PickAttempt a;
    a.map_id = target.id;
    a.map_class = target.class_name;
    a.true_index = match[m];
    if (a.true_index >= 0) a.true_name = scene.objects[static_cast<size_t>(a.true_index)].name;
    const GraspPlan& plan = plans[m];
    if (!plan.ok) {  // map order only
      a.why = plan.why;
      run.attempts.push_back(std::move(a));
      continue;
    }
    a.planned = true;
    const GraspCandidate& c = plan.chosen();
    a.kind = c.kind;
    a.score = c.score;
    if (a.true_index < 0) {
      a.why = "no true object within " + std::to_string(static_cast<int>(100 * options.match_gate_m)) +
              " cm of the map object (a false positive)";
      run.attempts.push_back(std::move(a));
      continue;
    }
    const size_t ti = static_cast<size_t>(a.true_index);
    physics::GraspTrialPoses poses;
    poses.T_world_ee_pregrasp = executed(c.q_pregrasp);
    poses.T_world_ee_grasp = executed(c.q_grasp);
    poses.T_world_ee_lift = executed(c.q_lift);
    // Pre-shaped, the fingertips curl forward: the pads go where those tips are.
    poses.pad_front_z_m = c.pad_front_z_m;
    poses.open_gap_m = c.open_gap_m;
    const physics::GraspTrialResult r = physics::run_grasp_trial(world, ti, poses, options.trial);
    a.success = r.success;
    a.lift_m = r.lift_m;
    a.why = r.why;
    if (r.success) {
      world.remove_object(ti);  // put away
      run.map_after.objects.erase(run.map_after.objects.begin() + static_cast<std::ptrdiff_t>(current_index(m)));
      // One obstacle fewer: the objects without a feasible grasp that a neighbour blocked,
      // and those near the picked one (a better grasp may be free now), are planned again.
      for (size_t k = 0; k < n; ++k) {
        if (done[k] || !planned[k]) continue;
        const double d = (map.objects[k].centre.head<2>() - target.centre.head<2>()).norm();
        if (plans[k].ok ? d <= options.replan_radius_m : blocked_by_neighbours(plans[k])) planned[k] = false;
      }
    } else {
      world.open_fingers(1.0);
      Eigen::Isometry3d up = world.ee_pose();
      up.translation().z() += 0.10;
      world.move_ee(up, 0.1);
    }
    run.attempts.push_back(std::move(a));
  }
  return run;
}

}  // namespace activemap::hw::grasp
