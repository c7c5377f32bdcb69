#include "activemap/hw/grasp/place_tasks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "object_footprint.hpp"

namespace activemap::hw::grasp {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<size_t> of_class(const slam::ObjectMap& map, const std::string& cls) {
  std::vector<size_t> out;
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (map.objects[i].class_name == cls && slam::valid_object(map.objects[i])) out.push_back(i);
  return out;
}

double cylinder_volume(const slam::MapObject& o) {
  const UprightSolid s = upright_solid(o);
  return kPi * s.horizontal_half[0] * s.horizontal_half[1] * 2.0 * s.half_height;
}

double height_of(const slam::MapObject& o) { return 2.0 * upright_solid(o).half_height; }

double radius_of(const slam::MapObject& o) {
  const FootprintShape f = footprint_of(o);
  return f.disc ? f.half[0] : std::hypot(f.half[0], f.half[1]);
}

std::string missing(const std::string& task, const std::string& what) {
  return task + " needs " + what + " in the map";
}

// A line of slots for `members` (already in order, left to right), or why none fits.
TaskGoals line_up(const slam::ObjectMap& map, const std::vector<size_t>& members, const std::vector<double>& keys,
                  const std::string& cls, const TaskLayoutOptions& opt) {
  TaskGoals out;
  double max_r = 0.0;
  for (size_t m : members) max_r = std::max(max_r, radius_of(map.objects[m]));
  const double spacing = 2.0 * max_r + opt.slot_gap_m;
  const int k = static_cast<int>(members.size());
  std::vector<FootprintShape> feet;
  for (const auto& o : map.objects) feet.push_back(footprint_of(o));
  double best_cost = std::numeric_limits<double>::infinity();
  double best_x = 0.0, best_y = 0.0;
  for (double x = opt.line_x_min_m; x <= opt.line_x_max_m + 1e-9; x += opt.line_x_step_m) {
    for (double yc = -opt.line_y_span_m; yc <= opt.line_y_span_m + 1e-9; yc += opt.line_y_step_m) {
      double cost = opt.reach_weight * std::abs(x - opt.reach_x_m);
      bool free = true;
      for (int j = 0; j < k && free; ++j) {
        const Eigen::Vector2d slot(x, yc + (0.5 * (k - 1) - j) * spacing);
        const slam::MapObject& mine = map.objects[members[static_cast<size_t>(j)]];
        const double r = radius_of(mine);
        if ((slot.array() - r - opt.desk_edge_margin_m < opt.desk_min.array()).any() ||
            (slot.array() + r + opt.desk_edge_margin_m > opt.desk_max.array()).any()) {
          free = false;
          break;
        }
        for (size_t i = 0; i < map.objects.size(); ++i) {
          if (i == members[static_cast<size_t>(j)] || !slam::valid_object(map.objects[i])) continue;
          if (distance_to_footprint(slot, feet[i]) < r + opt.slot_clearance_m) {
            free = false;
            break;
          }
        }
        cost += (slot - mine.centre.head<2>()).norm();
      }
      if (free && cost < best_cost) {
        best_cost = cost;
        best_x = x;
        best_y = yc;
      }
    }
  }
  if (!std::isfinite(best_cost)) {
    std::ostringstream w;
    w << "no free line for " << k << " " << cls << "s (" << 100.0 * spacing
      << " cm apart) on the desk: every line in reach meets another object";
    out.why = w.str();
    return out;
  }
  for (int j = 0; j < k; ++j) {
    TaskGoal g;
    g.map_index = members[static_cast<size_t>(j)];
    g.map_id = map.objects[g.map_index].id;
    g.map_class = cls;
    g.slot = j;
    g.goal_xy = Eigen::Vector2d(best_x, best_y + (0.5 * (k - 1) - j) * spacing);
    g.key = keys[static_cast<size_t>(j)];
    out.goals.push_back(g);
  }
  // Any order works (every slot is clear of every other object): left to right.
  out.ok = true;
  return out;
}

}  // namespace

const char* place_task_name(PlaceTask t) {
  switch (t) {
    case PlaceTask::kBlocksIntoCup: return "blocks-into-cup";
    case PlaceTask::kSortCups: return "sort-cups";
    case PlaceTask::kSortBottles: return "sort-bottles";
  }
  return "?";
}

std::optional<PlaceTask> parse_place_task(const std::string& name) {
  for (PlaceTask t : {PlaceTask::kBlocksIntoCup, PlaceTask::kSortCups, PlaceTask::kSortBottles})
    if (name == place_task_name(t)) return t;
  return std::nullopt;
}

std::vector<std::string> place_task_names() { return {"blocks-into-cup", "sort-cups", "sort-bottles"}; }

TaskGoals plan_task_goals(PlaceTask task, const slam::ObjectMap& map, const TaskLayoutOptions& options) {
  TaskGoals out;
  const std::string name = place_task_name(task);
  if (task == PlaceTask::kBlocksIntoCup) {
    const std::vector<size_t> blocks = of_class(map, "block"), cups = of_class(map, "cup");
    if (blocks.empty()) {
      out.why = missing(name, "at least one object of class block");
      return out;
    }
    if (cups.empty()) {
      out.why = missing(name, "at least one object of class cup");
      return out;
    }
    size_t cup = cups.front();
    for (size_t c : cups)
      if (cylinder_volume(map.objects[c]) > cylinder_volume(map.objects[cup])) cup = c;
    for (size_t b : blocks) {
      TaskGoal g;
      g.map_index = b;
      g.map_id = map.objects[b].id;
      g.map_class = "block";
      g.into_cup = true;
      g.cup_map_id = map.objects[cup].id;
      g.cup_map_index = cup;
      g.goal_xy = map.objects[cup].centre.head<2>();
      g.key = cylinder_volume(map.objects[cup]);
      out.goals.push_back(g);
    }
    // The nearest block first.
    std::stable_sort(out.goals.begin(), out.goals.end(), [&](const TaskGoal& a, const TaskGoal& b) {
      return (map.objects[a.map_index].centre.head<2>() - a.goal_xy).norm() <
             (map.objects[b.map_index].centre.head<2>() - b.goal_xy).norm();
    });
    out.ok = true;
    return out;
  }
  const bool cups = task == PlaceTask::kSortCups;
  const std::string cls = cups ? "cup" : "bottle";
  std::vector<size_t> members = of_class(map, cls);
  if (members.size() < 2) {
    out.why = missing(name, "at least two objects of class " + cls + " (found " + std::to_string(members.size()) + ")");
    return out;
  }
  auto key = [&](size_t i) { return cups ? cylinder_volume(map.objects[i]) : height_of(map.objects[i]); };
  std::stable_sort(members.begin(), members.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  std::vector<double> keys;
  for (size_t m : members) keys.push_back(key(m));
  return line_up(map, members, keys, cls, options);
}

}  // namespace activemap::hw::grasp
