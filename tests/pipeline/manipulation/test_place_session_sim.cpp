// The place session run in the simulator's grasp world (hw::grasp::SimManipulator with
// hollow cups) on assets/scenes/placement.yaml, from a map holding block_a and cup_large at
// their true poses, and judged by the simulator's truth (check_place_task): the block ends
// inside the large cup, within its inner radius (3.65 cm), and block_b, which the map
// lacks, is reported as left out.
#include <gtest/gtest.h>

#include <filesystem>

#include "activemap/hw/grasp/sim_manipulator.hpp"
#include "activemap/hw/grasp/sim_place_check.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/pipeline/place_session.hpp"
#include "grasp_test_util.hpp"

namespace activemap::pipeline {
namespace {

using hw::grasp::test::kDeg;
using hw::grasp::test::mico;
using hw::grasp::test::standing;

TEST(PlaceSessionSim, TheBlockEndsInsideTheLargeCup) {
  const hw::sim::Scene scene =
      hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/placement.yaml");
  slam::ObjectMap map;
  map.objects = {standing(1, "block", slam::ObjectShape::cuboid, 0.28, 0.32, 20 * kDeg, {0.035, 0.035, 0.035}),
                 standing(2, "cup", slam::ObjectShape::cylinder, 0.45, 0.165, 0, {0.085, 0.085, 0.12})};
  hw::grasp::SimManipulatorOptions sim_options;
  sim_options.hollow_cups = true;
  hw::grasp::SimManipulator sim(scene, mico(), map, sim_options);
  PlaceSessionOptions options;
  options.layout.desk_min = scene.desk.min_corner();
  options.layout.desk_max = scene.desk.max_corner();
  auto session = PlaceSession::create(mico(), map, hw::grasp::PlaceTask::kBlocksIntoCup, sim, options);
  ASSERT_TRUE(session.ok()) << session.why();
  const auto run = session->run();
  ASSERT_TRUE(run.ok()) << run.why();
  ASSERT_EQ(run->goals.size(), 1u);
  EXPECT_TRUE(run->goals[0].placed) << run->goals[0].why;
  EXPECT_GT(run->duration_s, 5.0);  // simulated: grasp, carry, release, settle

  std::vector<hw::grasp::ExecutedPlaceGoal> executed;
  for (const auto& g : run->goals) executed.push_back({g.goal, g.placed});
  const hw::grasp::PlaceTaskCheck check = hw::grasp::check_place_task(sim, run->task, executed);
  ASSERT_EQ(check.goals.size(), 1u);
  EXPECT_EQ(check.goals[0].true_name, "block_a");
  EXPECT_EQ(check.goals[0].cup_true_name, "cup_large");
  EXPECT_TRUE(check.goals[0].success) << check.goals[0].why;
  EXPECT_LT(check.goals[0].error_m, 0.0365);
  EXPECT_TRUE(check.success);
  EXPECT_EQ(check.true_left_out, (std::vector<std::string>{"block_b"}));
}

}  // namespace
}  // namespace activemap::pipeline
