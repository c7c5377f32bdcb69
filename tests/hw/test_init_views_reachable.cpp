// The init views (SPEC 5) must be views the arm can actually take on every shipped scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "activemap/hw/arm/arm_collision.hpp"
#include "activemap/hw/arm/inverse_kinematics.hpp"
#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;

TEST(InitViewsReachable, EveryShippedSceneCanBeSeenFromItsFourInitViews) {
  std::vector<std::string> files = {"assets/scenes/default.yaml"};
  for (int i = 1; i <= 7; ++i) files.push_back("assets/scenes/paper/scene" + std::to_string(i) + ".yaml");
  std::vector<std::string> household;  // issue 17: every file there
  for (const auto& e : std::filesystem::directory_iterator(activemap::testing::source_dir() / "assets/scenes/household"))
    if (e.path().extension() == ".yaml") household.push_back("assets/scenes/household/" + e.path().filename().string());
  std::sort(household.begin(), household.end());
  EXPECT_GE(household.size(), 7u);
  files.insert(files.end(), household.begin(), household.end());
  for (const auto& f : files) {
    const hw::sim::Scene scene = hw::sim::load_scene_or_throw(activemap::testing::source_dir() / f);
    const hw::arm::ArmModel model = hw::arm::load_arm_model(scene.arm);
    hw::arm::InverseKinematics ik(model);
    hw::arm::ArmCollision collision(model);
    collision.set_scene(hw::arm::collision_scene(scene));
    const auto views = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                                             scene.arm.T_world_base.translation().head<2>());
    hw::arm::JointVector seed = model.home();
    for (size_t k = 0; k < views.size(); ++k) {
      const hw::arm::IkResult r = ik.reach_camera_pose(views[k], seed);
      ASSERT_TRUE(r.ok) << f << " view " << k;
      EXPECT_FALSE(collision.in_collision(r.q)) << f << " view " << k;
      seed = r.q;
    }
  }
}
