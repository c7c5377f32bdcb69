// The pick session's planning, order and map updates through a recording test double of
// hw::Manipulator (no physics; the real planner, KDL and FCL): best-first takes the
// crowded box last, map order takes it first; a held grasp is put away and leaves the map;
// a grasp that slips opens the gripper, raises the hand and keeps the map's object; a grasp
// the manipulator refuses is reported without any recovery; a failing manipulator stops the
// session with the map object named; bad options and a too-wide object are reported.
#include <gtest/gtest.h>

#include "activemap/pipeline/pick_session.hpp"
#include "grasp_test_util.hpp"
#include "recording_manipulator.hpp"

namespace activemap::pipeline {
namespace {

using hw::grasp::test::mico;
using hw::grasp::test::standing;

// Scene 7's row: a tall box with a bottle and a cup 1 cm off its long sides.
slam::ObjectMap crowded_row() {
  slam::ObjectMap map;
  map.objects = {standing(1, "box", slam::ObjectShape::cuboid, 0.42, 0.0, 0.0, {0.16, 0.07, 0.22}),
                 standing(2, "bottle", slam::ObjectShape::cylinder, 0.42, 0.08, 0.0, {0.07, 0.07, 0.22}),
                 standing(3, "cup", slam::ObjectShape::cylinder, 0.42, -0.085, 0.0, {0.08, 0.08, 0.10})};
  return map;
}

slam::ObjectMap two_apart() {
  slam::ObjectMap map;
  map.objects = {standing(1, "block", slam::ObjectShape::cuboid, 0.40, -0.12, 0.0, {0.05, 0.05, 0.05}),
                 standing(2, "can", slam::ObjectShape::cylinder, 0.45, 0.12, 0.0, {0.066, 0.066, 0.12})};
  return map;
}

TEST(PickSessionPlanning, BestFirstTakesTheCrowdedBoxLastAndEmptiesTheMap) {
  test::RecordingManipulator arm;
  auto session = PickSession::create(mico(), crowded_row(), arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->attempts.size(), 3u);
  EXPECT_EQ(run->attempts.back().map_id, 1);  // the box: no room for level fingers until both are gone
  for (const auto& a : run->attempts) {
    EXPECT_TRUE(a.planned) << a.map_id << ": " << a.why;
    EXPECT_TRUE(a.success) << a.map_id;
    EXPECT_DOUBLE_EQ(a.lift_m, 0.10);  // the manipulator's report
  }
  const std::vector<int> ids = arm.grasped_ids();
  ASSERT_EQ(ids.size(), 3u);
  EXPECT_EQ(ids[2], 1);
  EXPECT_EQ(arm.call_names(),
            (std::vector<std::string>{"grasp", "put_away", "grasp", "put_away", "grasp", "put_away"}));
  EXPECT_TRUE(run->map_after.objects.empty());
  EXPECT_TRUE(session->done());
}

TEST(PickSessionPlanning, MapOrderTakesTheBoxFirst) {
  test::RecordingManipulator arm;
  PickSessionOptions options;
  options.best_first = false;
  auto session = PickSession::create(mico(), crowded_row(), arm, options);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  EXPECT_EQ(arm.grasped_ids(), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(run->map_after.objects.empty());
}

TEST(PickSessionPlanning, OneStepAtATimeFollowsTheMap) {
  test::RecordingManipulator arm;
  auto session = PickSession::create(mico(), two_apart(), arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto first = session->step();
  ASSERT_TRUE(first.ok()) << first.why();
  EXPECT_TRUE(first->success);
  ASSERT_EQ(session->map().objects.size(), 1u);
  EXPECT_NE(session->map().objects[0].id, first->map_id);  // the picked one left the map
  EXPECT_FALSE(session->done());
  const auto second = session->step();
  ASSERT_TRUE(second.ok()) << second.why();
  EXPECT_TRUE(session->done());
  EXPECT_TRUE(session->map().objects.empty());
  EXPECT_EQ(session->attempts().size(), 2u);
  EXPECT_THROW((void)session->step(), std::logic_error);
}

TEST(PickSessionPlanning, ASlippedGraspOpensRaisesAndKeepsTheObject) {
  test::RecordingManipulator arm;
  arm.slips = {1};
  auto session = PickSession::create(mico(), two_apart(), arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->attempts.size(), 2u);
  const PickAttempt& slipped = run->attempts[0].map_id == 1 ? run->attempts[0] : run->attempts[1];
  EXPECT_TRUE(slipped.planned);
  EXPECT_FALSE(slipped.success);
  EXPECT_EQ(slipped.why, "slipped 1");
  EXPECT_DOUBLE_EQ(slipped.lift_m, 0.01);
  ASSERT_EQ(run->map_after.objects.size(), 1u);
  EXPECT_EQ(run->map_after.objects[0].id, 1);
  // After the slip: the fingers open 1 s and the hand rises 10 cm; nothing is put away.
  size_t k = 0;
  while (!(arm.calls[k].what == "grasp" && arm.calls[k].map_id == 1)) ++k;
  ASSERT_LT(k + 2, arm.calls.size());
  EXPECT_EQ(arm.calls[k + 1].what, "open_gripper");
  EXPECT_DOUBLE_EQ(arm.calls[k + 1].value, 1.0);
  EXPECT_EQ(arm.calls[k + 2].what, "raise_hand");
  EXPECT_DOUBLE_EQ(arm.calls[k + 2].value, 0.10);
}

TEST(PickSessionPlanning, ARefusedGraspIsReportedWithoutRecovery) {
  test::RecordingManipulator arm;
  arm.refuses = {2};
  auto session = PickSession::create(mico(), two_apart(), arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  const PickAttempt& refused = run->attempts[0].map_id == 2 ? run->attempts[0] : run->attempts[1];
  EXPECT_TRUE(refused.planned);
  EXPECT_FALSE(refused.success);
  EXPECT_EQ(refused.why, "refused 2");
  ASSERT_EQ(run->map_after.objects.size(), 1u);
  EXPECT_EQ(run->map_after.objects[0].id, 2);
  // The refused grasp is followed by nothing: no open, no raise; the other one is put away.
  const std::vector<std::string> expected = run->attempts[0].map_id == 1
                                                ? std::vector<std::string>{"grasp", "put_away", "grasp"}
                                                : std::vector<std::string>{"grasp", "grasp", "put_away"};
  EXPECT_EQ(arm.call_names(), expected);
}

TEST(PickSessionPlanning, AFailingManipulatorStopsTheSession) {
  test::RecordingManipulator arm;
  arm.fail_on = "put_away";
  auto session = PickSession::create(mico(), two_apart(), arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.status().kind(), ErrorKind::kFailure);
  EXPECT_NE(run.why().find("pick of map object"), std::string::npos) << run.why();
  EXPECT_NE(run.why().find("put_away failed"), std::string::npos) << run.why();
  EXPECT_TRUE(session->done());
  EXPECT_EQ(arm.grasped_ids().size(), 1u);
}

TEST(PickSessionPlanning, ATooWideObjectIsNotGrasped) {
  test::RecordingManipulator arm;
  slam::ObjectMap map;
  map.objects = {standing(4, "book", slam::ObjectShape::cuboid, 0.37, 0.12, 0.0, {0.15, 0.21, 0.03})};
  auto session = PickSession::create(mico(), map, arm);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->attempts.size(), 1u);
  EXPECT_FALSE(run->attempts[0].planned);
  EXPECT_NE(run->attempts[0].why.find("too wide"), std::string::npos) << run->attempts[0].why;
  EXPECT_TRUE(arm.calls.empty());
  EXPECT_EQ(run->map_after.objects.size(), 1u);
}

TEST(PickSessionPlanning, BadOptionsAreBadInputNamingTheOption) {
  test::RecordingManipulator arm;
  PickSessionOptions options;
  options.motion.hold_s = -1.0;
  std::string why;
  EXPECT_FALSE(options.validate(&why));
  EXPECT_NE(why.find("motion.hold_s"), std::string::npos) << why;
  const auto session = PickSession::create(mico(), two_apart(), arm, options);
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(session.why().find("motion.hold_s must be >= 0"), std::string::npos) << session.why();
  EXPECT_TRUE(PickSessionOptions{}.validate(nullptr));
}

}  // namespace
}  // namespace activemap::pipeline

namespace activemap::pipeline {
namespace {

// Issue 16's living map: each pick is heard as started, held and put away, in map order.
TEST(PickSessionPlanning, TheObserverHearsEachPickPutAway) {
  test::RecordingManipulator arm;
  PickSessionOptions options;
  options.best_first = false;
  auto session = PickSession::create(mico(), two_apart(), arm, options);
  ASSERT_TRUE(session.ok()) << session.why();
  std::vector<std::pair<int, ManipulationEvent::Kind>> events;
  session->set_observer([&](const ManipulationEvent& e) { events.push_back({e.map_id, e.kind}); });
  ASSERT_TRUE(session->run().ok());
  using K = ManipulationEvent::Kind;
  EXPECT_EQ(events, (std::vector<std::pair<int, K>>{{1, K::grasp_started}, {1, K::grasp_held}, {1, K::put_away},
                                                    {2, K::grasp_started}, {2, K::grasp_held}, {2, K::put_away}}));
}

}  // namespace
}  // namespace activemap::pipeline
