// Placement goals come from the map alone: the sort order follows the map's sizes even where
// they disagree with the true sizes; the largest cup is the map's largest; a map without
// the classes a task needs says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "activemap/hw/grasp/place_tasks.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

using test::standing;

// The placement scene's objects at their true poses, as map objects of their class and
// true size, except where `size_of` says otherwise.
slam::ObjectMap truth_map(const sim::Scene& scene, const std::map<std::string, Eigen::Vector3d>& size_of = {}) {
  slam::ObjectMap map;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const auto it = size_of.find(o.name);
    const Eigen::Vector3d size = it != size_of.end() ? it->second : o.size;
    map.objects.push_back(standing(static_cast<int>(i + 1), o.class_name.c_str(),
                                   o.shape == sim::Shape::kCylinder ? slam::ObjectShape::cylinder : slam::ObjectShape::cuboid,
                                   o.position.x(), o.position.y(), o.yaw, size));
  }
  return map;
}

const sim::Scene& placement_scene() {
  static const sim::Scene s =
      sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/placement.yaml");
  return s;
}

std::string name_of(const slam::ObjectMap& map, const TaskGoal& g) {
  return placement_scene().objects[static_cast<size_t>(map.objects[g.map_index].id - 1)].name;
}

// Names of the goals' objects from left to right (decreasing goal y).
std::vector<std::string> left_to_right(const slam::ObjectMap& map, std::vector<TaskGoal> goals) {
  std::sort(goals.begin(), goals.end(), [](const TaskGoal& a, const TaskGoal& b) { return a.goal_xy.y() > b.goal_xy.y(); });
  std::vector<std::string> out;
  for (const auto& g : goals) out.push_back(name_of(map, g));
  return out;
}

TEST(PlaceTasks, CupsSortedByTrueVolumesOnTheTruthMap) {
  const slam::ObjectMap map = truth_map(placement_scene());
  const TaskGoals g = plan_task_goals(PlaceTask::kSortCups, map);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_EQ(left_to_right(map, g.goals), (std::vector<std::string>{"cup_small", "cup_mid", "cup_large"}));
  // Slots one line, 2 r_max + 6 cm apart, slot 0 leftmost.
  ASSERT_EQ(g.goals.size(), 3u);
  for (const auto& goal : g.goals) EXPECT_NEAR(goal.goal_xy.x(), g.goals[0].goal_xy.x(), 1e-9);
  EXPECT_NEAR(g.goals[0].goal_xy.y() - g.goals[1].goal_xy.y(), 0.085 + 0.06, 1e-9);
  EXPECT_GT(g.goals[0].goal_xy.y(), g.goals[2].goal_xy.y());
}

TEST(PlaceTasks, SortOrderComesFromTheMapSizesNotTheTruth) {
  // The map thinks the small cup is the largest and the tall bottle the shortest.
  const slam::ObjectMap map = truth_map(placement_scene(), {{"cup_small", {0.11, 0.11, 0.12}},
                                                            {"bottle_tall", {0.065, 0.065, 0.10}}});
  const TaskGoals cups = plan_task_goals(PlaceTask::kSortCups, map);
  ASSERT_TRUE(cups.ok) << cups.why;
  EXPECT_EQ(left_to_right(map, cups.goals), (std::vector<std::string>{"cup_mid", "cup_large", "cup_small"}));
  const TaskGoals bottles = plan_task_goals(PlaceTask::kSortBottles, map);
  ASSERT_TRUE(bottles.ok) << bottles.why;
  EXPECT_EQ(left_to_right(map, bottles.goals), (std::vector<std::string>{"bottle_tall", "bottle_short", "bottle_mid"}));
  // And the largest cup for the blocks is the map's largest.
  const TaskGoals blocks = plan_task_goals(PlaceTask::kBlocksIntoCup, map);
  ASSERT_TRUE(blocks.ok) << blocks.why;
  ASSERT_EQ(blocks.goals.size(), 2u);
  for (const auto& goal : blocks.goals) {
    EXPECT_TRUE(goal.into_cup);
    EXPECT_EQ(placement_scene().objects[static_cast<size_t>(goal.cup_map_id - 1)].name, "cup_small");
  }
}

TEST(PlaceTasks, SlotsAreClearOfEveryOtherObject) {
  const slam::ObjectMap map = truth_map(placement_scene());
  for (PlaceTask t : {PlaceTask::kSortCups, PlaceTask::kSortBottles}) {
    const TaskGoals g = plan_task_goals(t, map);
    ASSERT_TRUE(g.ok) << g.why;
    for (const auto& goal : g.goals)
      for (size_t i = 0; i < map.objects.size(); ++i) {
        if (i == goal.map_index) continue;
        const double r_other = std::hypot(map.objects[i].half_extents.x(), map.objects[i].half_extents.y());
        EXPECT_GT((map.objects[i].centre.head<2>() - goal.goal_xy).norm(),
                  map.objects[goal.map_index].half_extents.x() + r_other * 0.7);
      }
  }
}

TEST(PlaceTasks, MissingClassesGiveAReason) {
  slam::ObjectMap map;
  map.objects = {standing(1, "block", slam::ObjectShape::cuboid, 0.3, 0.1, 0.0, {0.035, 0.035, 0.035}),
                 standing(2, "bottle", slam::ObjectShape::cylinder, 0.4, 0.0, 0.0, {0.065, 0.065, 0.2})};
  const TaskGoals a = plan_task_goals(PlaceTask::kBlocksIntoCup, map);
  EXPECT_FALSE(a.ok);
  EXPECT_NE(a.why.find("class cup"), std::string::npos) << a.why;
  const TaskGoals b = plan_task_goals(PlaceTask::kSortBottles, map);
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.why.find("two objects of class bottle (found 1)"), std::string::npos) << b.why;
  EXPECT_EQ(parse_place_task("sort-cups"), PlaceTask::kSortCups);
  EXPECT_FALSE(parse_place_task("sort-books").has_value());
}

}  // namespace
}  // namespace activemap::hw::grasp
