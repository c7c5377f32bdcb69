#pragma once
// The placement tasks of issue 8 and their goals, decided from the object map alone (its
// classes and sizes, never the truth):
//   blocks-into-cup - every map object of class "block" into the largest "cup" (by map
//                     volume, pi r^2 h);
//   sort-cups       - the map's cups in a line, smallest volume on the left as seen from
//                     the arm (world +y is left: the arm looks along +x);
//   sort-bottles    - the map's bottles in a line, shortest on the left.
// A line is parallel to world y at some x; its slots are one largest diameter plus a gap
// apart; it goes where every slot is clear of every other map object's footprint (and of
// the desk's edge), at the least total travel of the objects, preferring slots nearer the
// arm's comfortable reach.
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/map/object_map.hpp"

namespace activemap::hw::grasp {

enum class PlaceTask { kBlocksIntoCup, kSortCups, kSortBottles };
const char* place_task_name(PlaceTask t);
std::optional<PlaceTask> parse_place_task(const std::string& name);
std::vector<std::string> place_task_names();

struct TaskLayoutOptions {
  double slot_gap_m = 0.06;          // between neighbouring objects in a line, m
  double slot_clearance_m = 0.06;    // a slot's disc to any other object's footprint, m (room for the hand)
  double desk_edge_margin_m = 0.05;  // slots stay this far inside the desk, m
  double line_x_min_m = 0.26, line_x_max_m = 0.52, line_x_step_m = 0.01;   // world x of the line
  double line_y_span_m = 0.16, line_y_step_m = 0.01;  // the line's centre in [-span, span], m
  double reach_x_m = 0.36;           // preferred line x (the MICO's comfortable reach), m
  double reach_weight = 1.0;         // cost per m of |x - reach_x| (travel counts 1 per m)
  // The desk's extent in the world (x, y), m; slots must lie inside it.
  Eigen::Vector2d desk_min{0.1, -0.4}, desk_max{0.7, 0.4};
};

struct TaskGoal {
  size_t map_index = 0;         // the object to move, index into the map the goals came from
  int map_id = -1;
  std::string map_class;
  bool into_cup = false;        // true: dropped into the cup; false: a slot on the desk
  int cup_map_id = -1;          // into_cup: the cup's map id
  size_t cup_map_index = 0;
  int slot = -1;                // a slot on the desk: 0 is the leftmost seen from the arm
  Eigen::Vector2d goal_xy{0, 0};  // world, m
  double key = 0.0;             // what ordered it: cup volume (m^3), bottle height (m); blocks: 0
};

struct TaskGoals {
  bool ok = false;
  std::string why;              // when !ok: the map lacks the classes, or no line fits
  std::vector<TaskGoal> goals;  // in the order to carry them out
};

TaskGoals plan_task_goals(PlaceTask task, const slam::ObjectMap& map, const TaskLayoutOptions& options = {});

}  // namespace activemap::hw::grasp
