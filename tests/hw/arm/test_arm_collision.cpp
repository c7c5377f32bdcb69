// Collision of the arm (FCL, real meshes) with the desk plane, objects and itself.
#include <gtest/gtest.h>

#include <limits>

#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/map_collision_scene.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "arm_test_util.hpp"

namespace activemap::hw::arm {
namespace {
using test::mico;
using test::mico_collision;

// The end effector pointing straight down (approach = world -z) at p.
slam::Isometry3 ee_down_at(const Eigen::Vector3d& p) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear().col(0) = Eigen::Vector3d::UnitX();
  T.linear().col(1) = -Eigen::Vector3d::UnitY();
  T.linear().col(2) = -Eigen::Vector3d::UnitZ();
  T.translation() = p;
  return T;
}

TEST(ArmCollision, FoldedHomePoseIsFree) {
  const CollisionReport r = mico_collision().check(mico().home());
  EXPECT_FALSE(r.collides) << r.str();
}

TEST(ArmCollision, WristThroughTheDeskCollides) {
  InverseKinematics ik(mico());
  // Fingertips 15 cm below the desk surface: the hand and wrist pass through it.
  const IkResult r = ik.solve_base_ee(ee_down_at({0.35, 0.0, -0.15}), mico().home());
  ASSERT_TRUE(r.ok) << r.why;
  const CollisionReport c = mico_collision().check(r.q);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.second, "desk") << c.str();
  // The same pose 25 cm higher (fingertips 10 cm above the desk) is free.
  const IkResult up = ik.solve_base_ee(ee_down_at({0.35, 0.0, 0.10}), r.q);
  ASSERT_TRUE(up.ok) << up.why;
  EXPECT_FALSE(mico_collision().check(up.q).collides) << mico_collision().check(up.q).str();
}

TEST(ArmCollision, ObjectAroundTheHandCollidesAndAFarOneDoesNot) {
  ArmCollision collision(mico());
  const JointVector q = mico().home();
  const Eigen::Vector3d hand = mico().T_world_ee(q).translation();
  Obstacle box;
  box.shape = Obstacle::Shape::kBox;
  box.size = {0.06, 0.06, 0.06};
  box.T_world_obstacle.translation() = hand;
  box.name = "box";
  Obstacle can;
  can.shape = Obstacle::Shape::kCylinder;
  can.size = {0.07, 0.07, 0.12};
  can.T_world_obstacle.translation() = Eigen::Vector3d(0.6, 0.3, 0.06);
  can.name = "can";
  collision.set_scene({true, 0.0, {box, can}});
  const CollisionReport c = collision.check(q);
  EXPECT_TRUE(c.collides);
  EXPECT_EQ(c.second, "box") << c.str();
  collision.set_scene({true, 0.0, {can}});
  EXPECT_FALSE(collision.check(q).collides) << collision.check(q).str();
}

TEST(ArmCollision, RaisedDeskReachesTheArm) {
  ArmCollision collision(mico());
  collision.set_scene({true, 0.35, {}});  // a desk plane above the elbow
  EXPECT_TRUE(collision.check(mico().home()).collides);
}

TEST(ArmCollision, SelfCollisionPairsSkipNeighbours) {
  const auto pairs = mico_collision().self_pairs();
  EXPECT_FALSE(pairs.empty());
  for (const auto& [a, b] : pairs) {
    EXPECT_FALSE(a == "m1n6s200_link_1" && b == "m1n6s200_link_2");
    EXPECT_FALSE(a == "m1n6s200_link_5" && b == "m1n6s200_link_6");
  }
  // Folding the hand back into the base collides with the arm itself.
  std::mt19937_64 rng(3);
  int self = 0;
  ArmCollision no_desk(mico());
  no_desk.set_scene({false, 0.0, {}});
  for (int i = 0; i < 400; ++i) {
    const CollisionReport r = no_desk.check(mico().random_within_limits(rng));
    if (r.collides) ++self;
  }
  EXPECT_GT(self, 0);
  EXPECT_LT(self, 200);
}

TEST(ArmCollision, SceneObjectsBecomeObstacles) {
  sim::Scene scene;
  scene.desk.height = 0.02;
  sim::SceneObject cup;
  cup.name = "cup";
  cup.shape = sim::Shape::kCylinder;
  cup.position = {0.4, 0.1};
  cup.size = {0.08, 0.08, 0.1};
  scene.objects.push_back(cup);
  const CollisionScene c = collision_scene(scene);
  EXPECT_DOUBLE_EQ(c.desk_height, 0.02);
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_EQ(c.obstacles[0].shape, Obstacle::Shape::kCylinder);
  EXPECT_NEAR(c.obstacles[0].T_world_obstacle.translation().z(), 0.07, 1e-12);
  EXPECT_EQ(c.obstacles[0].name, "cup");
}

}  // namespace
}  // namespace activemap::hw::arm

namespace activemap::hw::arm {
namespace {

// The map's solids in the collision scene: grown by the safety margin, invalid ones left
// out; a map box around the hand blocks it, the same box 1.5 cm clear of the hand does only
// with the margin.
TEST(MapCollisionScene, TheMapsSolidsGrowByTheMarginAndBlockTheArm) {
  slam::ObjectMap map;
  slam::MapObject box;
  box.id = 3;
  box.class_name = "box";
  box.shape = slam::ObjectShape::cuboid;
  box.half_extents = {0.03, 0.04, 0.05};
  box.centre = {0.5, 0.1, 0.05};
  slam::MapObject can = box;
  can.id = 4;
  can.shape = slam::ObjectShape::cylinder;
  can.half_extents = {0.035, 0.035, 0.06};
  slam::MapObject broken = box;
  broken.id = 5;
  broken.half_extents.x() = std::numeric_limits<double>::quiet_NaN();
  map.objects = {box, can, broken};
  const CollisionScene c = collision_scene_from_map(map, 0.01, 0.02);
  EXPECT_TRUE(c.has_desk);
  EXPECT_EQ(c.desk_height, 0.01);
  ASSERT_EQ(c.obstacles.size(), 2u);
  EXPECT_LT((c.obstacles[0].size - Eigen::Vector3d(0.10, 0.12, 0.14)).norm(), 1e-12);
  EXPECT_EQ(c.obstacles[0].shape, Obstacle::Shape::kBox);
  EXPECT_EQ(c.obstacles[1].shape, Obstacle::Shape::kCylinder);
  EXPECT_LT((c.obstacles[1].size - Eigen::Vector3d(0.11, 0.11, 0.16)).norm(), 1e-12);
  EXPECT_NE(c.obstacles[0].name.find("box_3"), std::string::npos);
  // What depth saw that the map does not explain: a box, grown too.
  slam::DeskBox seen;
  seen.footprint = {{0.23, 0.25}, 0.5, {0.03, 0.05}};
  seen.bottom_z = 0.0;
  seen.top_z = 0.15;
  const CollisionScene with_seen = collision_scene_from_map(map, 0.01, 0.02, {seen});
  ASSERT_EQ(with_seen.obstacles.size(), 3u);
  EXPECT_LT((with_seen.obstacles[2].size - Eigen::Vector3d(0.10, 0.14, 0.19)).norm(), 1e-12);
  EXPECT_LT((with_seen.obstacles[2].T_world_obstacle.translation() - Eigen::Vector3d(0.23, 0.25, 0.075)).norm(), 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(with_seen.obstacles[2].T_world_obstacle.linear()).angle(), 0.5, 1e-12);
  EXPECT_NE(with_seen.obstacles[2].name.find("seen in depth"), std::string::npos);

  // An 8 cm map cube around the hand collides; slid up until it is just free, then 1.5 cm
  // more, it is free with no margin and blocked with 2 cm (the collision's own 1 cm
  // obstacle margin is off here).
  ArmCollisionOptions co;
  co.obstacle_margin_m = 0.0;
  ArmCollision collision(test::mico(), co);
  const JointVector q = test::mico().home();
  slam::MapObject cube;
  cube.id = 1;
  cube.class_name = "cube";
  cube.half_extents = {0.04, 0.04, 0.04};
  const Eigen::Vector3d hand = test::mico().T_world_ee(q).translation();
  const auto blocked = [&](double dz, double margin) {
    cube.centre = hand + Eigen::Vector3d(0.0, 0.0, dz);
    map.objects = {cube};
    collision.set_scene(collision_scene_from_map(map, -1.0, margin));
    return collision.check(q);
  };
  ASSERT_TRUE(blocked(0.0, 0.0).collides) << "the cube around the hand";
  double free_dz = -1.0;
  for (double dz = 0.0; dz < 0.5; dz += 0.001)
    if (!blocked(dz, 0.0).collides) {
      free_dz = dz;
      break;
    }
  ASSERT_GT(free_dz, 0.0) << "the cube never came free of the arm";
  EXPECT_FALSE(blocked(free_dz + 0.015, 0.0).collides);
  const CollisionReport r = blocked(free_dz + 0.015, 0.02);
  EXPECT_TRUE(r.collides);
  EXPECT_NE(r.second.find("cube_1 (map)"), std::string::npos) << r.str();
}

}  // namespace
}  // namespace activemap::hw::arm
