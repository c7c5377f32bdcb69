// Where a task goal's object is let go and where it rests, from the map alone: on a slot,
// upright 5 mm above the desk and resting on it; into a 12 cm cup, 2 cm above its rim over
// its axis, leaning by up to 35 deg, and resting on its 8 mm bottom.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/place_goal.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

slam::ObjectMap block_and_cup() {
  slam::ObjectMap map;
  map.objects = {test::standing(1, "block", slam::ObjectShape::cuboid, 0.28, 0.32, 0.3, {0.04, 0.04, 0.04}),
                 test::standing(2, "cup", slam::ObjectShape::cylinder, 0.45, 0.165, 0, {0.085, 0.085, 0.12})};
  return map;
}

TEST(PlaceGoal, OnASlotTheObjectIsLetGoJustAboveTheDeskAndRestsOnIt) {
  TaskGoal goal;
  goal.map_id = 1;
  goal.goal_xy = Eigen::Vector2d(0.35, -0.1);
  const TaskPlaceTarget t = place_target(block_and_cup(), goal);
  EXPECT_TRUE(t.release.centre_world.isApprox(Eigen::Vector3d(0.35, -0.1, 0.02 + 0.005)));
  EXPECT_EQ(t.release.tilts_deg, std::vector<double>{0.0});
  EXPECT_TRUE(t.rest_centre.isApprox(Eigen::Vector3d(0.35, -0.1, 0.02)));
}

TEST(PlaceGoal, IntoACupTheObjectIsLetGoAboveTheRimAndRestsOnTheBottom) {
  TaskGoal goal;
  goal.map_id = 1;
  goal.into_cup = true;
  goal.cup_map_id = 2;
  goal.goal_xy = Eigen::Vector2d(0.45, 0.165);
  const TaskPlaceTarget t = place_target(block_and_cup(), goal);
  EXPECT_TRUE(t.release.centre_world.isApprox(Eigen::Vector3d(0.45, 0.165, 0.12 + 0.02 + 0.02)));
  EXPECT_EQ(t.release.tilts_deg, (std::vector<double>{0.0, 20.0, -20.0, 35.0, -35.0}));
  EXPECT_TRUE(t.rest_centre.isApprox(Eigen::Vector3d(0.45, 0.165, 0.008 + 0.02)));
  goal.cup_map_id = 9;
  EXPECT_THROW((void)place_target(block_and_cup(), goal), std::out_of_range);
}

}  // namespace
}  // namespace activemap::hw::grasp
