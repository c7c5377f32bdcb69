#include "activemap/hw/grasp/place_session.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "format_cm.hpp"
#include "noisy_execution.hpp"
#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;


Eigen::Isometry3d lerp(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  return T;
}

// The world's motions cut into frame-long pieces, with a frame after each (when a sink is set).
struct Motion {
  physics::GraspWorld& world;
  const PlaceFrameSink& sink;
  double frame_dt_s;
  double pad_front_z_m = 0.0;

  void frame() const {
    if (sink) sink(world, pad_front_z_m);
  }
  void move(const Eigen::Isometry3d& to, double speed_mps) {
    if (!sink) return world.move_ee(to, speed_mps);
    const Eigen::Isometry3d from = world.ee_pose();
    const double dist = (to.translation() - from.translation()).norm();
    const double angle = Eigen::Quaterniond(from.linear()).angularDistance(Eigen::Quaterniond(to.linear()));
    const double duration = std::max(dist / speed_mps, angle / 0.5);
    const int n = std::max(1, static_cast<int>(std::ceil(duration / frame_dt_s)));
    for (int i = 1; i <= n; ++i) {
      world.move_ee(lerp(from, to, static_cast<double>(i) / n), speed_mps);
      frame();
    }
  }
  void wait(double s) {
    if (!sink) return world.wait(s);
    for (double left = s; left > 1e-9; left -= frame_dt_s) {
      world.wait(std::min(left, frame_dt_s));
      frame();
    }
  }
  void close(double s) {
    world.close_fingers(0.0);
    wait(s);
  }
  void open(double s) {
    world.open_fingers(0.0);
    wait(s);
  }
};

size_t index_of(const slam::ObjectMap& map, int id) {
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (map.objects[i].id == id) return i;
  return map.objects.size();
}

}  // namespace

PlaceRun run_place_task(const sim::Scene& scene, const arm::ArmModel& model, const slam::ObjectMap& map, PlaceTask task,
                        PlaceSessionOptions options, const PlaceFrameSink& sink) {
  PlaceRun run;
  run.task = task;
  run.map_after = map;
  options.layout.desk_min = scene.desk.min_corner();
  options.layout.desk_max = scene.desk.max_corner();
  const TaskGoals goals = plan_task_goals(task, map, options.layout);
  if (!goals.ok) {
    run.why = goals.why;
    return run;
  }
  const PickOptions& po = options.pick;
  const GripperGeometry g = gripper_geometry(model);
  GraspPlanner grasp_planner(model, g, po.planner);
  PlacePlanner place_planner(model, options.place);
  const arm::JointVector home = model.home();
  physics::GraspWorld world(scene.desk.height, grasp_objects(scene, po.object_friction, /*hollow_cups=*/true),
                            gripper_bodies(g, po.finger_force_n),
                            model.T_world_ee(home) * Eigen::Translation3d(0, 0, -0.05));
  const double t0 = world.time_s();
  Motion motion{world, sink, options.frame_dt_s};
  motion.pad_front_z_m = g.pad_front_z_m;
  motion.frame();
  const std::vector<int> match = match_map_to_scene(map, scene, po.match_gate_m);
  const double sigma = po.joint_noise_rad >= 0.0 ? po.joint_noise_rad : scene.arm.encoder_noise_rad;
  NoisyExecution executed(model, sigma, po.seed);
  auto retreat_up = [&] {
    motion.open(0.8);
    Eigen::Isometry3d up = world.ee_pose();
    up.translation().z() += 0.10;
    motion.move(up, 0.1);
  };

  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  for (const TaskGoal& goal : goals.goals) {
    GoalResult gr;
    gr.goal = goal;
    gr.true_index = match[goal.map_index];
    if (gr.true_index >= 0) gr.true_name = scene.objects[static_cast<size_t>(gr.true_index)].name;
    const std::string label = goal.map_class + " " + std::to_string(goal.map_id) + " (" +
                              (gr.true_name.empty() ? "no true object" : gr.true_name) + ") -> " +
                              (goal.into_cup ? "cup " + std::to_string(goal.cup_map_id)
                                             : "slot " + std::to_string(goal.slot));
    say(label + ": planning");
    if (goal.into_cup) gr.cup_true_index = match[goal.cup_map_index];
    const size_t idx = index_of(run.map_after, goal.map_id);
    if (gr.true_index < 0 || (goal.into_cup && gr.cup_true_index < 0)) {
      gr.why = "no true object within " + format_cm(po.match_gate_m) + " of the map object (a false positive)";
      run.goals.push_back(gr);
      continue;
    }
    // The place goal of the object in hand.
    const slam::MapObject& held = run.map_after.objects[idx];
    const double half_h = upright_solid(held).half_height;
    const double desk_z = desk_height_below(run.map_after.table, goal.goal_xy.x(), goal.goal_xy.y());
    PlaceGoal pg;
    double rest_z = desk_z + half_h;  // the object's centre once it rests (for the map)
    if (goal.into_cup) {
      const slam::MapObject& cup = run.map_after.objects.at(index_of(run.map_after, goal.cup_map_id));
      const double rim = upright_solid(cup).top_z;
      pg.centre_world = Eigen::Vector3d(cup.centre.x(), cup.centre.y(), rim + options.cup_release_m + half_h);
      pg.tilts_deg = {0.0, 20.0, -20.0, 35.0, -35.0};
      rest_z = rim - 2.0 * upright_solid(cup).half_height + options.cup_bottom_m + half_h;
    } else {
      pg.centre_world = Eigen::Vector3d(goal.goal_xy.x(), goal.goal_xy.y(), desk_z + half_h + options.desk_release_m);
    }
    // The best grasp that can also be placed there.
    PlacePlan pp;
    std::string place_why;
    const GraspPlan plan = grasp_planner.plan(run.map_after, idx, home, [&](GraspCandidate& cand) {
      PlacePlan p = place_planner.plan(run.map_after, idx, cand, pg);
      if (!p.ok) {
        cand.why = "place: " + p.why;
        if (place_why.empty()) place_why = cand.why;
        return false;
      }
      pp = std::move(p);
      return true;
    });
    if (!plan.ok) {
      gr.why = place_why.empty() ? "grasp: " + plan.why : "no grasp that can be placed: " + plan.why;
      say(label + ": " + gr.why);
      run.goals.push_back(gr);
      continue;
    }
    const GraspCandidate& c = plan.chosen();
    gr.grasp_kind = grasp_kind_name(c.kind);
    say(label + ": " + gr.grasp_kind + " grasp, carry over " + std::to_string(pp.T_world_ee_carry.size()) +
        " poses; executing");
    // Grasp.
    const size_t ti = static_cast<size_t>(gr.true_index);
    world.set_open_gap(c.open_gap_m > 0.0 ? c.open_gap_m : 1e9);
    world.set_pad_front(c.pad_front_z_m);
    motion.pad_front_z_m = c.pad_front_z_m;
    world.teleport_ee(executed(c.q_pregrasp));
    motion.wait(0.1);
    motion.move(executed(c.q_grasp), po.trial.approach_speed_mps);
    motion.close(po.trial.close_s);
    motion.move(executed(c.q_lift), po.trial.approach_speed_mps);
    motion.wait(0.3);
    const double lifted = world.lowest_z(ti) - world.desk_z();
    if (!world.between_fingers(ti) || lifted < 0.5 * po.planner.lift_m) {
      gr.why = "the grasp did not hold: the object is " + format_cm(lifted) + " above the desk after the lift" +
               (world.between_fingers(ti) ? "" : ", not between the fingers");
      say(label + ": " + gr.why);
      retreat_up();
      run.goals.push_back(gr);
      continue;
    }
    gr.grasped = true;
    // Carry, put down, release, retreat.
    for (size_t k = 1; k < pp.T_world_ee_carry.size(); ++k) motion.move(pp.T_world_ee_carry[k], options.carry_speed_mps);
    motion.move(executed(pp.q_place), po.trial.approach_speed_mps);
    motion.open(1.0);
    motion.move(executed(pp.q_retreat), po.trial.approach_speed_mps);
    gr.placed = true;
    say(label + ": released");
    slam::MapObject& moved = run.map_after.objects[idx];
    moved.centre = Eigen::Vector3d(pg.centre_world.x(), pg.centre_world.y(), rest_z);
    moved.rpy.z() += pp.yaw_offset_rad;
    moved.rpy.z() = std::atan2(std::sin(moved.rpy.z()), std::cos(moved.rpy.z()));
    run.goals.push_back(gr);
  }
  motion.wait(options.settle_s);

  // The goals in the physics world.
  for (GoalResult& gr : run.goals) {
    if (gr.true_index < 0) continue;
    const size_t ti = static_cast<size_t>(gr.true_index);
    const Eigen::Isometry3d T = world.object_pose(ti);
    gr.final_centre = T.translation();
    if (!gr.placed) continue;  // why is the planner's or the grasp's
    if (gr.goal.into_cup) {
      const sim::SceneObject& cup = scene.objects[static_cast<size_t>(gr.cup_true_index)];
      const Eigen::Vector3d p = world.object_pose(static_cast<size_t>(gr.cup_true_index)).inverse() * T.translation();
      const double inner_r = 0.5 * cup.size.x() - options.cup_wall_m;
      const double radial = std::hypot(p.x(), p.y());
      gr.error_m = radial;
      const bool inside = radial < inner_r && p.z() < 0.5 * cup.size.z() && p.z() > -0.5 * cup.size.z();
      gr.success = inside;
      if (!inside)
        gr.why = "not inside " + cup.name + ": " + format_cm(radial) + " from its axis (inner radius " + format_cm(inner_r) + "), " +
                 format_cm(p.z() - 0.5 * cup.size.z()) + " from its rim";
    } else {
      const double err = (T.translation().head<2>() - gr.goal.goal_xy).norm();
      const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0)) * 180.0 / kPi;
      gr.error_m = err;
      gr.success = err <= options.goal_tolerance_m && tilt <= options.max_tilt_deg;
      if (!gr.success)
        gr.why = err > options.goal_tolerance_m
                     ? format_cm(err) + " from its goal (tolerance " + format_cm(options.goal_tolerance_m) + ")"
                     : "fell over (" + std::to_string(static_cast<int>(std::lround(tilt))) + " deg from upright)";
    }
  }
  bool all = !run.goals.empty();
  for (const auto& gr : run.goals) all = all && gr.success;
  run.order_ok = true;
  if (task != PlaceTask::kBlocksIntoCup) {
    // Left to right seen from the arm = decreasing world y.
    std::vector<const GoalResult*> by_y;
    for (const auto& gr : run.goals) by_y.push_back(&gr);
    std::stable_sort(by_y.begin(), by_y.end(),
                     [](const GoalResult* a, const GoalResult* b) { return a->final_centre.y() > b->final_centre.y(); });
    for (size_t j = 0; j < by_y.size(); ++j) run.order_ok = run.order_ok && by_y[j]->goal.slot == static_cast<int>(j);
  }
  run.success = all && run.order_ok;
  const std::string cls = task == PlaceTask::kBlocksIntoCup ? "block" : task == PlaceTask::kSortCups ? "cup" : "bottle";
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].class_name != cls) continue;
    bool moved = false;
    for (const auto& gr : run.goals) moved = moved || gr.true_index == static_cast<int>(i);
    if (!moved) run.true_left_out.push_back(scene.objects[i].name);
  }
  run.sim_s = world.time_s() - t0;
  return run;
}

}  // namespace activemap::hw::grasp
