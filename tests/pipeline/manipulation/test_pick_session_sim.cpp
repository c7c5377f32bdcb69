// The pick session run in the simulator's grasp world (hw::grasp::SimManipulator: Bullet,
// the scene's true objects, seeded joint noise), judged by the truth it holds: the map at
// the true pose of an isolated box picks it; a map 5 cm off fails; the map loses each
// picked object; a map object with nothing under it is reported as a false positive; the
// crowded box of scene 7 drops when taken first and is picked last, best first.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/pipeline/pick_session.hpp"
#include "sim_scene_util.hpp"

namespace activemap::pipeline {
namespace {

using hw::grasp::test::mico;
using hw::sim::Shape;
using test::as_map_object;
using test::true_object;

struct SimPick {
  PickRun run;
  std::vector<std::string> true_names;  // per attempt, "" for none
};

SimPick pick_in_sim(const hw::sim::Scene& scene, const slam::ObjectMap& map, const PickSessionOptions& options = {}) {
  hw::grasp::SimManipulator sim(scene, mico(), map);
  auto session = PickSession::create(mico(), map, sim, options);
  if (!session) throw std::runtime_error(session.why());
  auto run = session->run();
  if (!run) throw std::runtime_error(run.why());
  SimPick out{std::move(run).value(), {}};
  for (const auto& a : out.run.attempts) {
    const int t = sim.true_index(a.map_id);
    out.true_names.push_back(t >= 0 ? scene.objects[static_cast<size_t>(t)].name : "");
  }
  return out;
}

TEST(PickSessionSim, IsolatedBoxAtItsTruePoseIsPicked) {
  const auto box = true_object("box", "block", Shape::kCuboid, 0.42, 0.05, 0.3, {0.05, 0.07, 0.06}, 0.15);
  slam::ObjectMap map;
  map.objects = {as_map_object(box, 7)};
  const SimPick p = pick_in_sim(test::scene_of({box}), map);
  ASSERT_EQ(p.run.attempts.size(), 1u);
  const PickAttempt& a = p.run.attempts[0];
  EXPECT_TRUE(a.planned);
  EXPECT_EQ(p.true_names[0], "box");
  EXPECT_TRUE(a.success) << a.why;
  EXPECT_GE(a.lift_m, 0.08);
  EXPECT_TRUE(p.run.map_after.objects.empty());  // the map forgets the picked box
}

TEST(PickSessionSim, GraspFiveCentimetresOffFails) {
  const auto box = true_object("box", "block", Shape::kCuboid, 0.42, 0.05, 0.0, {0.05, 0.05, 0.06}, 0.15);
  for (const Eigen::Vector2d& off : {Eigen::Vector2d(0.0, 0.05), Eigen::Vector2d(0.05, 0.0)}) {
    slam::ObjectMap map;
    map.objects = {as_map_object(box, 1, off)};
    const SimPick p = pick_in_sim(test::scene_of({box}), map);
    ASSERT_EQ(p.run.attempts.size(), 1u);
    EXPECT_TRUE(p.run.attempts[0].planned) << p.run.attempts[0].why;
    EXPECT_FALSE(p.run.attempts[0].success) << "offset " << off.transpose();
    EXPECT_FALSE(p.run.attempts[0].why.empty());
    EXPECT_EQ(p.run.map_after.objects.size(), 1u);  // not picked: still in the map
  }
}

TEST(PickSessionSim, MapUpdatesAfterEachPickAndFalsePositivesAreReported) {
  const auto block = true_object("block", "block", Shape::kCuboid, 0.40, -0.12, 0.0, {0.05, 0.05, 0.05}, 0.08);
  const auto can = true_object("can", "can", Shape::kCylinder, 0.45, 0.12, 0.0, {0.066, 0.066, 0.12}, 0.35);
  slam::ObjectMap map;
  map.objects = {as_map_object(block, 1), as_map_object(can, 2),
                 hw::grasp::test::standing(3, "cup", slam::ObjectShape::cylinder, 0.55, 0.0, 0.0, {0.07, 0.07, 0.09})};
  const SimPick p = pick_in_sim(test::scene_of({block, can}), map);
  ASSERT_EQ(p.run.attempts.size(), 3u);
  EXPECT_TRUE(p.run.attempts[0].success) << p.run.attempts[0].why;
  EXPECT_TRUE(p.run.attempts[1].success) << p.run.attempts[1].why;
  EXPECT_EQ(p.true_names[1], "can");
  EXPECT_FALSE(p.run.attempts[2].success);
  EXPECT_EQ(p.true_names[2], "");
  EXPECT_EQ(p.run.attempts[2].why, "no true object within 10 cm of the map object (a false positive)");
  ASSERT_EQ(p.run.map_after.objects.size(), 1u);
  EXPECT_EQ(p.run.map_after.objects[0].id, 3);
}

TEST(PickSessionSim, TheMostAccessibleObjectFirstFreesACrowdedOne) {
  // Scene7's row: a tall box with a bottle and a cup 1 cm off its long sides. First in the
  // map, the box has no room for level fingers; picked best-first, the bottle and the cup
  // go first and the box after them, from straight above.
  const auto box = true_object("box", "box", Shape::kCuboid, 0.42, 0.0, 0.0, {0.16, 0.07, 0.22}, 0.4);
  const auto bottle = true_object("bottle", "bottle", Shape::kCylinder, 0.42, 0.08, 0.0, {0.07, 0.07, 0.22}, 0.5);
  const auto cup = true_object("cup", "cup", Shape::kCylinder, 0.42, -0.085, 0.0, {0.08, 0.08, 0.10}, 0.3);
  const auto scene = test::scene_of({box, bottle, cup});
  slam::ObjectMap map;
  map.objects = {as_map_object(box, 1), as_map_object(bottle, 2), as_map_object(cup, 3)};
  PickSessionOptions in_map_order;
  in_map_order.best_first = false;
  const SimPick first = pick_in_sim(scene, map, in_map_order);
  ASSERT_EQ(first.run.attempts.size(), 3u);
  EXPECT_EQ(first.true_names[0], "box");
  EXPECT_FALSE(first.run.attempts[0].success);  // its only free grasps lean and tilt the pinch: it drops

  const SimPick best = pick_in_sim(scene, map);
  ASSERT_EQ(best.run.attempts.size(), 3u);
  EXPECT_EQ(best.true_names.back(), "box");
  for (size_t k = 0; k < best.run.attempts.size(); ++k)
    EXPECT_TRUE(best.run.attempts[k].success) << best.true_names[k] << ": " << best.run.attempts[k].why;
  EXPECT_TRUE(best.run.map_after.objects.empty());
}

}  // namespace
}  // namespace activemap::pipeline
