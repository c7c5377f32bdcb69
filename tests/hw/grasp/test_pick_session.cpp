// Picks planned from a map and run in the physics grasp world against the scene's truth:
// the map at the true pose of an isolated box picks it; a map 5 cm off fails; the map
// loses each picked object; a map object with nothing under it is reported.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/pick_session.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

sim::SceneObject true_object(const char* name, sim::Shape shape, double x, double y, double yaw,
                             const Eigen::Vector3d& size, double mass) {
  sim::SceneObject o;
  o.name = name;
  o.class_name = shape == sim::Shape::kCuboid ? "block" : "can";
  o.shape = shape;
  o.position = Eigen::Vector2d(x, y);
  o.yaw = yaw;
  o.size = size;
  o.mass = mass;
  return o;
}

slam::MapObject as_map_object(const sim::SceneObject& o, int id, const Eigen::Vector2d& offset = {0, 0}) {
  return test::standing(id, o.class_name.c_str(),
                        o.shape == sim::Shape::kCuboid ? slam::ObjectShape::cuboid : slam::ObjectShape::cylinder,
                        o.position.x() + offset.x(), o.position.y() + offset.y(), o.yaw, o.size);
}

sim::Scene scene_of(std::vector<sim::SceneObject> objects) {
  sim::Scene s;
  s.objects = std::move(objects);
  s.arm.encoder_noise_rad = 0.0005;
  return s;
}

TEST(PickSession, IsolatedBoxAtItsTruePoseIsPicked) {
  const auto box = true_object("box", sim::Shape::kCuboid, 0.42, 0.05, 0.3, {0.05, 0.07, 0.06}, 0.15);
  const sim::Scene scene = scene_of({box});
  slam::ObjectMap map;
  map.objects = {as_map_object(box, 7)};
  const PickRun run = pick_all(scene, test::mico(), map);
  ASSERT_EQ(run.attempts.size(), 1u);
  const PickAttempt& a = run.attempts[0];
  EXPECT_TRUE(a.planned);
  EXPECT_EQ(a.true_name, "box");
  EXPECT_TRUE(a.success) << a.why;
  EXPECT_GE(a.lift_m, 0.08);
  EXPECT_TRUE(run.map_after.objects.empty());  // the map forgets the picked box
}

TEST(PickSession, GraspFiveCentimetresOffFails) {
  const auto box = true_object("box", sim::Shape::kCuboid, 0.42, 0.05, 0.0, {0.05, 0.05, 0.06}, 0.15);
  const sim::Scene scene = scene_of({box});
  for (const Eigen::Vector2d& off : {Eigen::Vector2d(0.0, 0.05), Eigen::Vector2d(0.05, 0.0)}) {
    slam::ObjectMap map;
    map.objects = {as_map_object(box, 1, off)};
    const PickRun run = pick_all(scene, test::mico(), map);
    ASSERT_EQ(run.attempts.size(), 1u);
    EXPECT_TRUE(run.attempts[0].planned) << run.attempts[0].why;
    EXPECT_FALSE(run.attempts[0].success) << "offset " << off.transpose();
    EXPECT_FALSE(run.attempts[0].why.empty());
    EXPECT_EQ(run.map_after.objects.size(), 1u);  // not picked: still in the map
  }
}

TEST(PickSession, MapUpdatesAfterEachPickAndFalsePositivesAreReported) {
  const auto block = true_object("block", sim::Shape::kCuboid, 0.40, -0.12, 0.0, {0.05, 0.05, 0.05}, 0.08);
  const auto can = true_object("can", sim::Shape::kCylinder, 0.45, 0.12, 0.0, {0.066, 0.066, 0.12}, 0.35);
  const sim::Scene scene = scene_of({block, can});
  slam::ObjectMap map;
  map.objects = {as_map_object(block, 1), as_map_object(can, 2),
                 test::standing(3, "cup", slam::ObjectShape::cylinder, 0.55, 0.0, 0.0, {0.07, 0.07, 0.09})};
  const PickRun run = pick_all(scene, test::mico(), map);
  ASSERT_EQ(run.attempts.size(), 3u);
  EXPECT_TRUE(run.attempts[0].success) << run.attempts[0].why;
  EXPECT_TRUE(run.attempts[1].success) << run.attempts[1].why;
  EXPECT_EQ(run.attempts[1].true_name, "can");
  EXPECT_FALSE(run.attempts[2].success);
  EXPECT_EQ(run.attempts[2].true_index, -1);
  EXPECT_NE(run.attempts[2].why.find("false positive"), std::string::npos) << run.attempts[2].why;
  ASSERT_EQ(run.map_after.objects.size(), 1u);
  EXPECT_EQ(run.map_after.objects[0].id, 3);
}

TEST(PickSession, TheMostAccessibleObjectFirstFreesACrowdedOne) {
  // Scene7's row: a tall box with a bottle and a cup 1 cm off its long sides. First in the
  // map, the box has no room for level fingers; picked best-first, the bottle and the cup
  // go first and the box after them, from straight above.
  const auto box = true_object("box", sim::Shape::kCuboid, 0.42, 0.0, 0.0, {0.16, 0.07, 0.22}, 0.4);
  const auto bottle = true_object("bottle", sim::Shape::kCylinder, 0.42, 0.08, 0.0, {0.07, 0.07, 0.22}, 0.5);
  const auto cup = true_object("cup", sim::Shape::kCylinder, 0.42, -0.085, 0.0, {0.08, 0.08, 0.10}, 0.3);
  const sim::Scene scene = scene_of({box, bottle, cup});
  slam::ObjectMap map;
  map.objects = {as_map_object(box, 1), as_map_object(bottle, 2), as_map_object(cup, 3)};
  PickOptions in_map_order;
  in_map_order.best_first = false;
  const PickRun first = pick_all(scene, test::mico(), map, in_map_order);
  ASSERT_EQ(first.attempts.size(), 3u);
  EXPECT_EQ(first.attempts[0].true_name, "box");
  EXPECT_FALSE(first.attempts[0].success);  // its only free grasps lean and tilt the pinch: it drops

  const PickRun best = pick_all(scene, test::mico(), map);
  ASSERT_EQ(best.attempts.size(), 3u);
  EXPECT_EQ(best.attempts.back().true_name, "box");
  for (const auto& a : best.attempts) EXPECT_TRUE(a.success) << a.true_name << ": " << a.why;
  EXPECT_TRUE(best.map_after.objects.empty());
}

}  // namespace
}  // namespace activemap::hw::grasp
