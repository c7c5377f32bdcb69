// The simulator's hw::Manipulator in the Bullet grasp world of a scene's true objects: a
// grasp planned for an isolated box holds, and without joint noise it is the physics
// room's grasp trial exactly (the same lift to the last bit); the held box is put away
// (its body leaves the world); a map object with no true object, or one the simulator was
// not given, is refused without the world moving; a frame sink gets a frame at once and
// one per frame period of motion; the arm's readings follow the hand in every frame (FK of
// the joints it reads is the world's hand pose), and with follow_approach the hand goes from
// home along the planned approach without joint jumps.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/scene_grasp_world.hpp"
#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

sim::Scene one_box_scene() {
  sim::SceneObject box;
  box.name = "box";
  box.class_name = "block";
  box.shape = sim::Shape::kCuboid;
  box.position = Eigen::Vector2d(0.42, 0.05);
  box.yaw = 0.3;
  box.size = Eigen::Vector3d(0.05, 0.07, 0.06);
  box.mass = 0.15;
  sim::Scene s;
  s.objects = {box};
  return s;
}

slam::ObjectMap map_of(const sim::Scene& scene) {
  const sim::SceneObject& o = scene.objects[0];
  slam::ObjectMap map;
  map.objects = {test::standing(7, "block", slam::ObjectShape::cuboid, o.position.x(), o.position.y(), o.yaw, o.size)};
  return map;
}

PlannedGrasp planned(const GraspCandidate& c) {
  PlannedGrasp g;
  g.approach = c.approach;
  g.q_pregrasp = c.q_pregrasp;
  g.q_grasp = c.q_grasp;
  g.q_lift = c.q_lift;
  g.open_gap_m = c.open_gap_m;
  g.pad_front_z_m = c.pad_front_z_m;
  return g;
}

TEST(SimManipulator, AGraspWithoutNoiseIsThePhysicsGraspTrial) {
  const sim::Scene scene = one_box_scene();
  const slam::ObjectMap map = map_of(scene);
  const GraspPlan plan = test::planner().plan(map, 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();

  SimManipulatorOptions options;
  options.joint_noise_rad = 0.0;
  SimManipulator sim(scene, test::mico(), map, options);
  EXPECT_EQ(sim.true_index(7), 0);
  const auto report = sim.grasp(map.objects[0], planned(c), GraspMotion{});
  ASSERT_TRUE(report.ok()) << report.why();
  EXPECT_TRUE(report->held) << report->why;
  EXPECT_TRUE(report->between_fingers);
  EXPECT_GE(report->lift_m, 0.08);

  // The same grasp as physics::run_grasp_trial in a twin world.
  const auto& model = test::mico();
  physics::GraspWorld twin(scene.desk.height, grasp_objects(scene, options.object_friction),
                           gripper_bodies(test::mico_gripper(), options.finger_force_n),
                           model.T_world_ee(model.home()) * Eigen::Translation3d(0, 0, -0.05));
  physics::GraspTrialPoses poses;
  poses.T_world_ee_pregrasp = model.T_world_ee(c.q_pregrasp);
  poses.T_world_ee_grasp = model.T_world_ee(c.q_grasp);
  poses.T_world_ee_lift = model.T_world_ee(c.q_lift);
  poses.pad_front_z_m = c.pad_front_z_m;
  poses.open_gap_m = c.open_gap_m;
  const physics::GraspTrialResult trial = physics::run_grasp_trial(twin, 0, poses);
  EXPECT_EQ(trial.success, report->held);
  EXPECT_EQ(report->lift_m, trial.lift_m);
  EXPECT_EQ(sim.time_s(), twin.time_s());

  ASSERT_TRUE(sim.put_away().ok());
  EXPECT_FALSE(sim.world().present(0));
  EXPECT_EQ(sim.put_away().kind(), ErrorKind::kBadInput);  // the hand is empty now
}

TEST(SimManipulator, AFalsePositiveOrAnUnknownMapObjectIsRefusedAndNothingMoves) {
  const sim::Scene scene = one_box_scene();
  slam::ObjectMap map = map_of(scene);
  map.objects.push_back(test::standing(8, "cup", slam::ObjectShape::cylinder, 0.30, -0.20, 0, {0.07, 0.07, 0.09}));
  SimManipulator sim(scene, test::mico(), map);
  EXPECT_EQ(sim.true_index(8), -1);
  const GraspPlan plan = test::planner().plan(map, 1, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const double t0 = sim.time_s();
  const auto phantom = sim.grasp(map.objects[1], planned(plan.chosen()), GraspMotion{});
  ASSERT_FALSE(phantom.ok());
  EXPECT_EQ(phantom.status().kind(), ErrorKind::kFailure);
  EXPECT_EQ(phantom.why(), "no true object within 10 cm of the map object (a false positive)");
  slam::MapObject stranger = map.objects[0];
  stranger.id = 99;
  const auto unknown = sim.grasp(stranger, planned(plan.chosen()), GraspMotion{});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().kind(), ErrorKind::kBadInput);
  EXPECT_NE(unknown.why().find("map object 99"), std::string::npos) << unknown.why();
  EXPECT_EQ(sim.time_s(), t0);
  EXPECT_EQ(sim.move_to(test::mico().home(), 0.0).kind(), ErrorKind::kBadInput);
}

TEST(SimManipulator, AFrameSinkGetsAFrameAtOnceAndOnePerFramePeriod) {
  const sim::Scene scene = one_box_scene();
  SimManipulatorOptions options;
  options.frame_dt_s = 0.05;
  SimManipulator sim(scene, test::mico(), map_of(scene), options);
  int frames = 0;
  sim.set_frame_sink([&](const physics::GraspWorld& world, double) {
    EXPECT_EQ(world.object_count(), 1u);
    ++frames;
  });
  EXPECT_EQ(frames, 1);
  ASSERT_TRUE(sim.wait(0.2).ok());
  EXPECT_EQ(frames, 1 + 4);
  ASSERT_TRUE(sim.raise_hand(0.012, 0.1).ok());  // 0.12 s at 0.1 m/s: three frames
  EXPECT_EQ(frames, 1 + 4 + 3);
}

// In every frame of a grasp the joints the arm reads put the hand where the world has it.
void expect_reading_is_the_hand(const SimManipulator& sim, const physics::GraspWorld& world, double pad_front_z_m) {
  const ArmReading r = sim.reading();
  const auto& model = test::mico();
  EXPECT_LT(arm::position_error_m(r.T_world_ee, world.ee_pose()), 1e-3);
  EXPECT_LT(arm::rotation_error_rad(r.T_world_ee, world.ee_pose()), 2e-3);
  EXPECT_LT(arm::position_error_m(r.T_world_ee, model.T_world_ee(r.q)), 1e-9);
  EXPECT_EQ(r.finger_gap_m, world.finger_gap_m());
  EXPECT_EQ(r.pad_front_z_m, pad_front_z_m);
}

TEST(SimManipulator, TheReadingsFollowTheHandInEveryFrameOfAGraspAndACarry) {
  const sim::Scene scene = one_box_scene();
  const slam::ObjectMap map = map_of(scene);
  const GraspPlan plan = test::planner().plan(map, 0, test::mico().home());
  ASSERT_TRUE(plan.ok) << plan.why;
  SimManipulatorOptions options;
  options.joint_noise_rad = 0.002;
  SimManipulator sim(scene, test::mico(), map, options);
  int frames = 0;
  sim.set_frame_sink([&](const physics::GraspWorld& world, double pad_front_z_m) {
    expect_reading_is_the_hand(sim, world, pad_front_z_m);
    ++frames;
  });
  const auto report = sim.grasp(map.objects[0], planned(plan.chosen()), GraspMotion{});
  ASSERT_TRUE(report.ok()) << report.why();
  EXPECT_TRUE(report->held) << report->why;
  EXPECT_GT(frames, 50);
  // The carry's Cartesian motion, then back to planned joints: the readings end at them
  // (up to the joint noise).
  slam::Isometry3 T = sim.world().ee_pose();
  T.translation() += Eigen::Vector3d(-0.05, 0.10, 0.03);
  ASSERT_TRUE(sim.move_hand({T}, 0.1).ok());
  ASSERT_TRUE(sim.move_to(plan.chosen().q_pregrasp, 0.1).ok());
  EXPECT_LT(test::mico().distance(sim.reading().q, plan.chosen().q_pregrasp), 0.02);
}

TEST(SimManipulator, FollowingTheApproachTheHandStartsAtHomeAndTheJointsNeverJump) {
  const sim::Scene scene = one_box_scene();
  const slam::ObjectMap map = map_of(scene);
  const auto& model = test::mico();
  const GraspPlan plan = test::planner().plan(map, 0, model.home());
  ASSERT_TRUE(plan.ok) << plan.why;
  const GraspCandidate& c = plan.chosen();
  ASSERT_GE(c.approach.q.size(), 2u);
  SimManipulatorOptions options;
  options.joint_noise_rad = 0.002;
  options.follow_approach = true;
  SimManipulator sim(scene, model, map, options);
  EXPECT_EQ(model.distance(sim.reading().q, model.home()), 0.0);
  EXPECT_LT(arm::position_error_m(sim.world().ee_pose(), model.T_world_ee(model.home())), 1e-9);
  std::vector<arm::JointVector> readings;
  sim.set_frame_sink([&](const physics::GraspWorld& world, double pad_front_z_m) {
    expect_reading_is_the_hand(sim, world, pad_front_z_m);
    readings.push_back(sim.reading().q);
  });
  const auto report = sim.grasp(map.objects[0], planned(c), GraspMotion{});
  ASSERT_TRUE(report.ok()) << report.why();
  EXPECT_TRUE(report->held) << report->why;
  ASSERT_GT(readings.size(), 10u);
  EXPECT_EQ(model.distance(readings.front(), model.home()), 0.0);
  double max_step = 0.0, closest_to_pregrasp = 1e9;
  for (size_t k = 1; k < readings.size(); ++k) {
    max_step = std::max(max_step, (readings[k] - readings[k - 1]).cwiseAbs().maxCoeff());
    closest_to_pregrasp = std::min(closest_to_pregrasp, model.distance(readings[k], c.q_pregrasp));
  }
  EXPECT_LT(max_step, 0.1);               // rad between frames
  EXPECT_LT(closest_to_pregrasp, 0.02);   // it went through the (noisy) pre-grasp
  // The approach took as long as the planned path (at least), not an instant.
  EXPECT_GE(sim.time_s(), 0.9 * c.approach.duration_s() + 0.1 + GraspMotion{}.close_s + GraspMotion{}.hold_s - 1e-6);
}

}  // namespace
}  // namespace activemap::hw::grasp
