// The simulator's judgement of placement goals (check_place_task) on bottles standing
// where the goals are: a slot at the true position holds, 3 cm off it does not (with the
// distance in the reason), a goal not placed is not judged; the sort order is read from
// the true objects' y (left = +y, slot 0); a true bottle no goal moved is left out; a map
// object with no true object is no goal of the truth, and a map cup with no true cup holds
// nothing.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/sim_place_check.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

sim::SceneObject bottle_at(const char* name, double x, double y) {
  sim::SceneObject o;
  o.name = name;
  o.class_name = "bottle";
  o.shape = sim::Shape::kCylinder;
  o.position = Eigen::Vector2d(x, y);
  o.size = Eigen::Vector3d(0.065, 0.065, 0.15);
  o.mass = 0.3;
  return o;
}

struct Desk {
  sim::Scene scene;
  slam::ObjectMap map;
  Desk() {
    scene.objects = {bottle_at("left", 0.40, 0.10), bottle_at("right", 0.40, -0.10), bottle_at("far", 0.60, 0.0)};
    for (int k = 0; k < 2; ++k) {
      const auto& o = scene.objects[static_cast<size_t>(k)];
      map.objects.push_back(
          test::standing(k + 1, "bottle", slam::ObjectShape::cylinder, o.position.x(), o.position.y(), 0, o.size));
    }
    map.objects.push_back(test::standing(3, "bottle", slam::ObjectShape::cylinder, 0.25, 0.3, 0, {0.065, 0.065, 0.15}));
    map.objects.push_back(test::standing(4, "cup", slam::ObjectShape::cylinder, 0.25, -0.3, 0, {0.08, 0.08, 0.1}));
  }
};

ExecutedPlaceGoal slot_goal(int map_id, int slot, double x, double y, bool placed = true) {
  ExecutedPlaceGoal g;
  g.goal.map_id = map_id;
  g.goal.map_class = "bottle";
  g.goal.slot = slot;
  g.goal.goal_xy = Eigen::Vector2d(x, y);
  g.placed = placed;
  return g;
}

TEST(SimPlaceCheck, ObjectsOnTheirSlotsInOrderSucceed) {
  const Desk d;
  const SimManipulator sim(d.scene, test::mico(), d.map);
  const PlaceTaskCheck c =
      check_place_task(sim, PlaceTask::kSortBottles, {slot_goal(1, 0, 0.40, 0.10), slot_goal(2, 1, 0.40, -0.10)});
  ASSERT_EQ(c.goals.size(), 2u);
  EXPECT_EQ(c.goals[0].true_name, "left");
  EXPECT_EQ(c.goals[1].true_name, "right");
  for (const auto& g : c.goals) {
    EXPECT_TRUE(g.success) << g.why;
    EXPECT_LT(g.error_m, 0.001);  // the bottles only settled
  }
  EXPECT_NEAR(c.goals[0].final_centre.z(), 0.075, 0.001);
  EXPECT_TRUE(c.order_ok);
  EXPECT_TRUE(c.success);
  EXPECT_EQ(c.true_left_out, (std::vector<std::string>{"far"}));
}

TEST(SimPlaceCheck, OffTheSlotWrongOrderNotPlacedAndPhantoms) {
  const Desk d;
  const SimManipulator sim(d.scene, test::mico(), d.map);
  const PlaceTaskCheck off = check_place_task(sim, PlaceTask::kSortBottles,
                                              {slot_goal(1, 0, 0.40, 0.13), slot_goal(2, 1, 0.40, -0.10, false)});
  EXPECT_FALSE(off.goals[0].success);
  EXPECT_NEAR(off.goals[0].error_m, 0.03, 0.001);
  EXPECT_EQ(off.goals[0].why, "3.0 cm from its goal (tolerance 2.0 cm)");
  EXPECT_FALSE(off.goals[1].success);  // not placed: not judged
  EXPECT_TRUE(off.goals[1].why.empty());
  EXPECT_EQ(off.goals[1].error_m, -1.0);
  EXPECT_FALSE(off.success);

  const PlaceTaskCheck swapped =
      check_place_task(sim, PlaceTask::kSortBottles, {slot_goal(1, 1, 0.40, 0.10), slot_goal(2, 0, 0.40, -0.10)});
  EXPECT_FALSE(swapped.order_ok);  // "left" has the larger y: it is slot 0 in the world
  EXPECT_FALSE(swapped.success);

  const PlaceTaskCheck phantom = check_place_task(sim, PlaceTask::kSortBottles, {slot_goal(3, 0, 0.25, 0.3)});
  EXPECT_EQ(phantom.goals[0].true_index, -1);
  EXPECT_FALSE(phantom.goals[0].success);
  EXPECT_EQ(phantom.true_left_out, (std::vector<std::string>{"left", "right", "far"}));
}

TEST(SimPlaceCheck, IntoACupThatIsNotThere) {
  const Desk d;
  const SimManipulator sim(d.scene, test::mico(), d.map);
  ExecutedPlaceGoal g = slot_goal(1, -1, 0.25, -0.3);
  g.goal.into_cup = true;
  g.goal.cup_map_id = 4;
  const PlaceTaskCheck c = check_place_task(sim, PlaceTask::kBlocksIntoCup, {g});
  ASSERT_EQ(c.goals.size(), 1u);
  EXPECT_EQ(c.goals[0].true_name, "left");
  EXPECT_EQ(c.goals[0].cup_true_index, -1);
  EXPECT_FALSE(c.goals[0].success);
  EXPECT_EQ(c.goals[0].why, "no true cup within 10 cm of the map's cup 4 (a false positive)");
  EXPECT_TRUE(c.order_ok);  // no order in a cup
  EXPECT_FALSE(c.success);
  EXPECT_TRUE(c.true_left_out.empty());  // the scene has no blocks
}

}  // namespace
}  // namespace activemap::hw::grasp
