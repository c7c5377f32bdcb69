// The place planner with the real MICO (KDL IK, FCL collision): a block grasped on the desk
// is placed at a reachable goal (the object's centre exactly there, the hand's grasp kept),
// carried high enough over a tall bottle in its way, and a goal out of the arm's reach
// returns a reason.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/place_planner.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

using test::mico;
using test::planner;
using test::standing;

constexpr double kBlock = 0.035;

struct Held {
  slam::ObjectMap map;
  GraspCandidate grasp;
};

Held grasp_block(double x, double y, std::vector<slam::MapObject> others = {}) {
  Held h;
  h.map.objects.push_back(standing(1, "block", slam::ObjectShape::cuboid, x, y, 0.3, Eigen::Vector3d::Constant(kBlock)));
  for (auto& o : others) h.map.objects.push_back(o);
  const GraspPlan plan = planner().plan(h.map, 0, mico().home());
  EXPECT_TRUE(plan.ok) << plan.why;
  if (plan.ok) h.grasp = plan.chosen();
  return h;
}

PlacePlanner& place_planner() {
  static PlacePlanner p(mico());
  return p;
}

TEST(PlacePlanner, ReachableGoalKeepsTheGrasp) {
  const Held h = grasp_block(0.30, 0.15);
  ASSERT_TRUE(h.grasp.feasible);
  PlaceGoal goal;
  goal.centre_world = Eigen::Vector3d(0.36, -0.05, 0.5 * kBlock + 0.005);
  const PlacePlan p = place_planner().plan(h.map, 0, h.grasp, goal);
  ASSERT_TRUE(p.ok) << p.why;
  EXPECT_LT((p.T_world_object_goal.translation() - goal.centre_world).norm(), 1e-9);
  // The hand holds the object as at the grasp.
  const slam::Isometry3 grip_at_grasp = h.map.objects[0].T_world_object().inverse() * h.grasp.T_world_ee_grasp;
  const slam::Isometry3 grip_at_place = p.T_world_object_goal.inverse() * p.T_world_ee_place;
  EXPECT_LT((grip_at_grasp.matrix() - grip_at_place.matrix()).norm(), 1e-9);
  // IK of the place joints gives the place pose within the tolerance; the retreat is above.
  EXPECT_LT((mico().T_world_ee(p.q_place).translation() - p.T_world_ee_place.translation()).norm(), 0.003);
  EXPECT_NEAR(p.T_world_ee_retreat.translation().z() - p.T_world_ee_place.translation().z(), 0.10, 1e-9);
  ASSERT_GE(p.T_world_ee_carry.size(), 2u);
}

TEST(PlacePlanner, CarriesOverATallObjectInTheWay) {
  const slam::MapObject bottle = standing(2, "bottle", slam::ObjectShape::cylinder, 0.33, 0.02, 0.0, {0.065, 0.065, 0.25});
  const Held h = grasp_block(0.33, 0.17, {bottle});
  ASSERT_TRUE(h.grasp.feasible);
  PlaceGoal goal;
  goal.centre_world = Eigen::Vector3d(0.33, -0.13, 0.5 * kBlock + 0.005);
  const PlacePlan p = place_planner().plan(h.map, 0, h.grasp, goal);
  ASSERT_TRUE(p.ok) << p.why;
  // The block's bottom clears the bottle's top by the carry clearance.
  const double bottom_below_ee = h.grasp.T_world_ee_grasp.translation().z();  // block bottom at z = 0
  EXPECT_GE(p.carry_z_m - bottom_below_ee, 0.25 + 0.03 - 1e-9);
  // Wherever the hand passes over the bottle (the carry's poses joined by straight lines,
  // as the physics moves it), the block's bottom is above its top.
  int over = 0;
  for (size_t k = 1; k < p.T_world_ee_carry.size(); ++k)
    for (int i = 0; i <= 20; ++i) {
      const Eigen::Vector3d t = p.T_world_ee_carry[k - 1].translation() +
                                (p.T_world_ee_carry[k].translation() - p.T_world_ee_carry[k - 1].translation()) * (i / 20.0);
      if ((t.head<2>() - Eigen::Vector2d(0.33, 0.02)).norm() > 0.05) continue;
      ++over;
      EXPECT_GT(t.z() - bottom_below_ee, 0.25 + 0.015);
    }
  EXPECT_GT(over, 0);
}

TEST(PlacePlanner, GoalOutOfReachReturnsAReason) {
  const Held h = grasp_block(0.30, 0.15);
  ASSERT_TRUE(h.grasp.feasible);
  PlaceGoal goal;
  goal.centre_world = Eigen::Vector3d(1.10, 0.0, 0.5 * kBlock + 0.005);
  const PlacePlan p = place_planner().plan(h.map, 0, h.grasp, goal);
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.why.find("place pose out of reach"), std::string::npos) << p.why;
  EXPECT_NE(p.why.find("no feasible place among 12 poses (12 yaws x 1 tilts)"), std::string::npos) << p.why;
}

}  // namespace
}  // namespace activemap::hw::grasp
