#include "activemap/hw/grasp/sim_place_check.hpp"

#include <algorithm>
#include <cmath>

#include "format_cm.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* task_class(PlaceTask task) {
  return task == PlaceTask::kBlocksIntoCup ? "block" : task == PlaceTask::kSortCups ? "cup" : "bottle";
}

// Whether the object (pose T) is inside the true cup `cup`.
void check_in_cup(const SimManipulator& sim, const Eigen::Isometry3d& T, const PlaceCheckOptions& options,
                  PlaceGoalCheck& c) {
  const sim::SceneObject& cup = sim.scene().objects[static_cast<size_t>(c.cup_true_index)];
  const Eigen::Vector3d p = sim.world().object_pose(static_cast<size_t>(c.cup_true_index)).inverse() * T.translation();
  const double inner_r = 0.5 * cup.size.x() - options.cup_wall_m;
  const double radial = std::hypot(p.x(), p.y());
  c.error_m = radial;
  c.success = radial < inner_r && p.z() < 0.5 * cup.size.z() && p.z() > -0.5 * cup.size.z();
  if (!c.success)
    c.why = "not inside " + cup.name + ": " + format_cm(radial) + " from its axis (inner radius " + format_cm(inner_r) +
            "), " + format_cm(p.z() - 0.5 * cup.size.z()) + " from its rim";
}

// Whether the object (pose T) stands on its slot.
void check_on_slot(const Eigen::Isometry3d& T, const TaskGoal& goal, const PlaceCheckOptions& options,
                   PlaceGoalCheck& c) {
  const double err = (T.translation().head<2>() - goal.goal_xy).norm();
  const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0)) * 180.0 / kPi;
  c.error_m = err;
  c.success = err <= options.goal_tolerance_m && tilt <= options.max_tilt_deg;
  if (!c.success)
    c.why = err > options.goal_tolerance_m
                ? format_cm(err) + " from its goal (tolerance " + format_cm(options.goal_tolerance_m) + ")"
                : "fell over (" + std::to_string(static_cast<int>(std::lround(tilt))) + " deg from upright)";
}

}  // namespace

PlaceTaskCheck check_place_task(const SimManipulator& sim, PlaceTask task, const std::vector<ExecutedPlaceGoal>& goals,
                                const PlaceCheckOptions& options) {
  const sim::Scene& scene = sim.scene();
  PlaceTaskCheck out;
  for (const ExecutedPlaceGoal& g : goals) {
    PlaceGoalCheck c;
    c.true_index = sim.true_index(g.goal.map_id);
    if (c.true_index >= 0) c.true_name = scene.objects[static_cast<size_t>(c.true_index)].name;
    if (g.goal.into_cup) {
      c.cup_true_index = sim.true_index(g.goal.cup_map_id);
      if (c.cup_true_index >= 0) c.cup_true_name = scene.objects[static_cast<size_t>(c.cup_true_index)].name;
    }
    if (c.true_index >= 0) {
      const Eigen::Isometry3d T = sim.world().object_pose(static_cast<size_t>(c.true_index));
      c.final_centre = T.translation();
      if (g.placed && !g.goal.into_cup) check_on_slot(T, g.goal, options, c);
      if (g.placed && g.goal.into_cup && c.cup_true_index >= 0) check_in_cup(sim, T, options, c);
      if (g.placed && g.goal.into_cup && c.cup_true_index < 0)
        c.why = "no true cup within " + std::to_string(static_cast<int>(100 * sim.options().match_gate_m)) +
                " cm of the map's cup " +
                std::to_string(g.goal.cup_map_id) + " (a false positive)";
    }
    out.goals.push_back(std::move(c));
  }
  bool all = !out.goals.empty();
  for (const auto& c : out.goals) all = all && c.success;
  out.order_ok = true;
  if (task != PlaceTask::kBlocksIntoCup) {
    // Left to right seen from the arm = decreasing world y.
    std::vector<size_t> by_y(goals.size());
    for (size_t k = 0; k < by_y.size(); ++k) by_y[k] = k;
    std::stable_sort(by_y.begin(), by_y.end(), [&](size_t a, size_t b) {
      return out.goals[a].final_centre.y() > out.goals[b].final_centre.y();
    });
    for (size_t j = 0; j < by_y.size(); ++j)
      out.order_ok = out.order_ok && goals[by_y[j]].goal.slot == static_cast<int>(j);
  }
  out.success = all && out.order_ok;
  const std::string cls = task_class(task);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].class_name != cls) continue;
    bool moved = false;
    for (const auto& c : out.goals) moved = moved || c.true_index == static_cast<int>(i);
    if (!moved) out.true_left_out.push_back(scene.objects[i].name);
  }
  return out;
}

}  // namespace activemap::hw::grasp
