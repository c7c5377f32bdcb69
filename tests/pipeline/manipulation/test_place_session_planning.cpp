// The place session's goals, grasp-and-place planning and map updates through a recording
// test double of hw::Manipulator (no physics; the real planners, KDL and FCL), on the
// objects of assets/scenes/placement.yaml as a map: sort-cups puts the smallest cup on the
// left slot and every cup on its slot in the map, with one grasp, carry, put-down, release
// and retreat per goal and the settle at the end; blocks-into-cup rests the block on the
// cup's bottom; a slipped grasp opens, raises and leaves the map alone; a map without a cup
// is a failure naming the class.
#include <gtest/gtest.h>

#include "activemap/pipeline/place_session.hpp"
#include "grasp_test_util.hpp"
#include "recording_manipulator.hpp"

namespace activemap::pipeline {
namespace {

using hw::grasp::PlaceTask;
using hw::grasp::test::kDeg;
using hw::grasp::test::mico;
using hw::grasp::test::standing;

constexpr int kCupMid = 1, kCupLarge = 2, kCupSmall = 3, kBlockA = 7;

// The placement scene's objects at their true poses.
slam::ObjectMap placement_map(bool with_cups = true) {
  slam::ObjectMap map;
  if (with_cups)
    map.objects = {standing(kCupMid, "cup", slam::ObjectShape::cylinder, 0.46, 0.30, 0, {0.075, 0.075, 0.090}),
                   standing(kCupLarge, "cup", slam::ObjectShape::cylinder, 0.45, 0.165, 0, {0.085, 0.085, 0.120}),
                   standing(kCupSmall, "cup", slam::ObjectShape::cylinder, 0.46, 0.04, 0, {0.060, 0.060, 0.070})};
  const std::vector<slam::MapObject> rest = {
      standing(4, "bottle", slam::ObjectShape::cylinder, 0.46, -0.09, 0, {0.065, 0.065, 0.250}),
      standing(5, "bottle", slam::ObjectShape::cylinder, 0.48, -0.21, 0, {0.065, 0.065, 0.150}),
      standing(6, "bottle", slam::ObjectShape::cylinder, 0.45, -0.33, 0, {0.065, 0.065, 0.200}),
      standing(kBlockA, "block", slam::ObjectShape::cuboid, 0.28, 0.32, 20 * kDeg, {0.035, 0.035, 0.035})};
  map.objects.insert(map.objects.end(), rest.begin(), rest.end());
  return map;
}

const slam::MapObject& with_id(const slam::ObjectMap& map, int id) {
  const slam::MapObject* o = map.find(id);
  if (!o) throw std::out_of_range("no map object " + std::to_string(id));
  return *o;
}

TEST(PlaceSessionPlanning, SortCupsPutsEachCupOnItsSlotInTheMap) {
  test::RecordingManipulator arm;
  auto session = PlaceSession::create(mico(), placement_map(), PlaceTask::kSortCups, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  ASSERT_EQ(session->goals().size(), 3u);
  for (const auto& g : session->goals()) {
    const int expected_slot = g.map_id == kCupSmall ? 0 : g.map_id == kCupMid ? 1 : 2;  // by volume, left first
    EXPECT_EQ(g.slot, expected_slot) << "cup " << g.map_id;
  }
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->goals.size(), 3u);
  for (const auto& g : run->goals) {
    EXPECT_TRUE(g.grasped && g.placed) << g.goal.map_id << ": " << g.why;
    EXPECT_FALSE(g.grasp_kind.empty());
    const slam::MapObject& cup = with_id(run->map_after, g.goal.map_id);
    EXPECT_NEAR((cup.centre.head<2>() - g.goal.goal_xy).norm(), 0.0, 1e-12);
    EXPECT_NEAR(cup.centre.z(), cup.half_extents.z(), 1e-12);  // standing on the desk z = 0
  }
  // Left to right seen from the arm (decreasing y): small, mid, large.
  EXPECT_GT(with_id(run->map_after, kCupSmall).centre.y(), with_id(run->map_after, kCupMid).centre.y());
  EXPECT_GT(with_id(run->map_after, kCupMid).centre.y(), with_id(run->map_after, kCupLarge).centre.y());
  std::vector<std::string> per_goal = {"grasp", "move_hand", "move_to", "open_gripper", "move_to"};
  std::vector<std::string> expected;
  for (int k = 0; k < 3; ++k) expected.insert(expected.end(), per_goal.begin(), per_goal.end());
  expected.push_back("wait");
  EXPECT_EQ(arm.call_names(), expected);
  // The manipulator's clock: per goal 1.5 s closing, 0.3 s still, 1 s opening; then 1 s settling.
  EXPECT_NEAR(run->duration_s, 3 * (1.5 + 0.3 + 1.0) + 1.0, 1e-9);
  EXPECT_TRUE(session->done());
}

TEST(PlaceSessionPlanning, ABlockIntoTheCupRestsOnItsBottomInTheMap) {
  test::RecordingManipulator arm;
  slam::ObjectMap map;
  map.objects = {with_id(placement_map(), kBlockA), with_id(placement_map(), kCupLarge)};
  auto session = PlaceSession::create(mico(), map, PlaceTask::kBlocksIntoCup, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  ASSERT_EQ(session->goals().size(), 1u);
  const auto goal = session->step();
  ASSERT_TRUE(goal.ok()) << goal.why();
  EXPECT_TRUE(goal->placed) << goal->why;
  EXPECT_TRUE(goal->goal.into_cup);
  EXPECT_EQ(goal->goal.cup_map_id, kCupLarge);
  EXPECT_TRUE(session->done());  // the last goal: settled
  const slam::MapObject& block = with_id(session->map(), kBlockA);
  EXPECT_NEAR(block.centre.x(), 0.45, 1e-12);
  EXPECT_NEAR(block.centre.y(), 0.165, 1e-12);
  EXPECT_NEAR(block.centre.z(), 0.008 + 0.0175, 1e-12);  // the cup's 8 mm bottom, then half the block
  EXPECT_EQ(arm.calls.back().what, "wait");
}

TEST(PlaceSessionPlanning, ASlippedGraspLeavesTheMapAlone) {
  test::RecordingManipulator arm;
  arm.slips = {kBlockA};
  slam::ObjectMap map;
  map.objects = {with_id(placement_map(), kBlockA), with_id(placement_map(), kCupLarge)};
  auto session = PlaceSession::create(mico(), map, PlaceTask::kBlocksIntoCup, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->goals.size(), 1u);
  EXPECT_FALSE(run->goals[0].grasped);
  EXPECT_FALSE(run->goals[0].placed);
  EXPECT_EQ(run->goals[0].why,
            "the grasp did not hold: the object is 1.0 cm above the desk after the lift, not between the fingers");
  EXPECT_EQ(arm.call_names(), (std::vector<std::string>{"grasp", "open_gripper", "raise_hand", "wait"}));
  EXPECT_DOUBLE_EQ(arm.calls[1].value, 0.8);
  EXPECT_DOUBLE_EQ(arm.calls[2].value, 0.10);
  EXPECT_NEAR((with_id(run->map_after, kBlockA).centre - with_id(map, kBlockA).centre).norm(), 0.0, 1e-15);
}

TEST(PlaceSessionPlanning, AMapWithoutACupIsAFailureNamingTheClass) {
  test::RecordingManipulator arm;
  const auto session = PlaceSession::create(mico(), placement_map(false), PlaceTask::kBlocksIntoCup, arm);
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.status().kind(), ErrorKind::kFailure);
  EXPECT_NE(session.why().find("class cup"), std::string::npos) << session.why();
  EXPECT_TRUE(arm.calls.empty());
}

TEST(PlaceSessionPlanning, BadOptionsAreBadInput) {
  test::RecordingManipulator arm;
  PlaceSessionOptions options;
  options.carry_speed_mps = 0.0;
  const auto session = PlaceSession::create(mico(), placement_map(), PlaceTask::kSortCups, arm, options);
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(session.why().find("carry_speed_mps must be > 0"), std::string::npos) << session.why();
}

}  // namespace
}  // namespace activemap::pipeline

namespace activemap::pipeline {
namespace {

// Issue 16's living map: the observer hears the grasp start (with the planned grasp pose),
// the hold and the placement, at the pose the session's map gives the object afterwards.
TEST(PlaceSessionPlanning, TheObserverHearsEveryGraspAndPlacementAtTheMapPose) {
  test::RecordingManipulator arm;
  auto session = PlaceSession::create(mico(), placement_map(), PlaceTask::kSortCups, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  std::vector<ManipulationEvent> events;
  session->set_observer([&](const ManipulationEvent& e) { events.push_back(e); });
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(events.size(), 9u);
  for (size_t g = 0; g < 3; ++g) {
    const ManipulationEvent& start = events[3 * g];
    EXPECT_EQ(start.kind, ManipulationEvent::Kind::grasp_started);
    EXPECT_EQ(events[3 * g + 1].kind, ManipulationEvent::Kind::grasp_held);
    const ManipulationEvent& placed = events[3 * g + 2];
    EXPECT_EQ(placed.kind, ManipulationEvent::Kind::placed);
    EXPECT_EQ(placed.map_id, start.map_id);
    const slam::MapObject& after = with_id(run->map_after, placed.map_id);
    EXPECT_LT((placed.object.centre - after.centre).norm(), 1e-12);
    EXPECT_EQ(placed.object.rpy, after.rpy);
    // The planned grasp pose holds the object between the fingertips: within the object's reach.
    EXPECT_LT((start.T_world_ee_grasp.translation() - start.object.centre).norm(), 0.15);
  }
}

TEST(PlaceSessionPlanning, TheObserverHearsASlippedGraspAsFailed) {
  test::RecordingManipulator arm;
  arm.slips = {kBlockA};
  slam::ObjectMap map;
  map.objects = {with_id(placement_map(), kBlockA), with_id(placement_map(), kCupLarge)};
  auto session = PlaceSession::create(mico(), map, PlaceTask::kBlocksIntoCup, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  std::vector<ManipulationEvent::Kind> kinds;
  session->set_observer([&](const ManipulationEvent& e) { kinds.push_back(e.kind); });
  ASSERT_TRUE(session->run().ok());
  EXPECT_EQ(kinds, (std::vector<ManipulationEvent::Kind>{ManipulationEvent::Kind::grasp_started,
                                                         ManipulationEvent::Kind::grasp_failed}));
}

}  // namespace
}  // namespace activemap::pipeline
