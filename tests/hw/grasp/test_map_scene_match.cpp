// Map objects matched to the simulated scene's true objects: the nearest footprint centre
// within the gate, each true object once, the rest -1.
#include <gtest/gtest.h>

#include "activemap/hw/grasp/map_scene_match.hpp"
#include "grasp_test_util.hpp"

namespace activemap::hw::grasp {
namespace {

sim::SceneObject block_at(const char* name, double x, double y) {
  sim::SceneObject o;
  o.name = name;
  o.class_name = "block";
  o.shape = sim::Shape::kCuboid;
  o.position = Eigen::Vector2d(x, y);
  o.size = Eigen::Vector3d::Constant(0.05);
  o.mass = 0.1;
  return o;
}

TEST(MapSceneMatch, MatchesMapObjectsToTheNearestTrueObject) {
  sim::Scene scene;
  scene.objects = {block_at("a", 0.4, 0.0), block_at("b", 0.5, 0.0)};
  slam::ObjectMap map;
  map.objects = {test::standing(1, "block", slam::ObjectShape::cuboid, 0.49, 0.01, 0, {0.05, 0.05, 0.05}),
                 test::standing(2, "block", slam::ObjectShape::cuboid, 0.41, 0.0, 0, {0.05, 0.05, 0.05}),
                 test::standing(3, "block", slam::ObjectShape::cuboid, 0.80, 0.0, 0, {0.05, 0.05, 0.05})};
  EXPECT_EQ(match_map_to_scene(map, scene, 0.10), (std::vector<int>{1, 0, -1}));
}

TEST(MapSceneMatch, EachTrueObjectIsTakenOnceByItsNearestMapObject) {
  sim::Scene scene;
  scene.objects = {block_at("a", 0.4, 0.0)};
  slam::ObjectMap map;
  map.objects = {test::standing(1, "block", slam::ObjectShape::cuboid, 0.43, 0.0, 0, {0.05, 0.05, 0.05}),
                 test::standing(2, "block", slam::ObjectShape::cuboid, 0.41, 0.0, 0, {0.05, 0.05, 0.05})};
  EXPECT_EQ(match_map_to_scene(map, scene, 0.10), (std::vector<int>{-1, 0}));
  EXPECT_EQ(match_map_to_scene(map, scene, 0.005), (std::vector<int>{-1, -1}));
}

}  // namespace
}  // namespace activemap::hw::grasp
