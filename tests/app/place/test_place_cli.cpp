// activemap place on assets/scenes/placement.yaml with a hand-made map holding one block and
// the large cup at their true poses: blocks-into-cup has one goal, which the physics world
// confirms (the block inside the hollow cup); place.json, place.md, run.json and the video
// are written. Bad input: an unknown task exits 2 listing the tasks; a map without a cup
// exits 1 with the reason.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/standing_object.hpp"
#include "common/temp_dir.hpp"

namespace activemap {
namespace {


const std::string kScene = "--scene assets/scenes/placement.yaml";

TEST(PlaceCli, OneBlockIntoTheLargeCup) {
  testing::TempDir dir;
  slam::ObjectMap map;
  map.objects = {test::standing_object(1, "block", slam::ObjectShape::cuboid, 0.28, 0.32, 20, Eigen::Vector3d::Constant(0.035)),
                 test::standing_object(2, "cup", slam::ObjectShape::cylinder, 0.45, 0.165, 0, {0.085, 0.085, 0.12})};
  slam::write_object_map(dir.path() / "map.json", map);
  const auto out = dir.path() / "run";
  const auto r = testing::run_activemap("-q place " + kScene + " --task blocks-into-cup --fps 5 --map " +
                                        (dir.path() / "map.json").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream f(out / "place.json");
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["task"], "blocks-into-cup");
  EXPECT_TRUE(j["success"].get<bool>());
  ASSERT_EQ(j["goals"].size(), 1u);
  EXPECT_EQ(j["goals"][0]["true_name"], "block_a");
  EXPECT_EQ(j["goals"][0]["cup_true_name"], "cup_large");
  EXPECT_TRUE(j["goals"][0]["success"].get<bool>());
  // The map has one of the scene's two blocks: the other is reported, not moved.
  EXPECT_EQ(j["true_left_out"], nlohmann::json::array({"block_b"}));
  // Inside: its centre within the cup's inner radius (3.65 cm).
  EXPECT_LT(j["goals"][0]["error_m"].get<double>(), 0.0365);
  EXPECT_TRUE(std::filesystem::exists(out / "place.md"));
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
  EXPECT_TRUE(std::filesystem::exists(out / j["video"].get<std::string>()));
  EXPECT_GT(std::filesystem::file_size(out / j["video"].get<std::string>()), 1000u);
}

TEST(PlaceCli, BadInput) {
  testing::TempDir dir;
  const std::string out = " --out " + (dir.path() / "run").string();
  const auto unknown = testing::run_activemap("place " + kScene + " --task stack-books --explore object" + out);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.output.find("blocks-into-cup, sort-cups, sort-bottles"), std::string::npos) << unknown.output;
  EXPECT_EQ(testing::run_activemap("place " + kScene + " --task sort-cups" + out).status, 2);  // no map
  EXPECT_EQ(testing::run_activemap("place " + kScene + " --task sort-cups --explore sideways" + out).status, 2);
  EXPECT_EQ(testing::run_activemap("place " + kScene + " --task sort-cups --map /nonexistent/map.json" + out).status, 2);
  EXPECT_EQ(testing::run_activemap("place " + kScene + " --task sort-cups --explore object --force 0" + out).status, 2);
  EXPECT_EQ(testing::run_activemap("place " + kScene + " --task sort-cups --explore object --fps -1" + out).status, 2);
  EXPECT_EQ(testing::run_activemap("place --scene /nonexistent.yaml --task sort-cups --map x.json" + out).status, 2);
  slam::ObjectMap map;
  map.objects = {test::standing_object(1, "block", slam::ObjectShape::cuboid, 0.28, 0.32, 20, Eigen::Vector3d::Constant(0.035))};
  slam::write_object_map(dir.path() / "map.json", map);
  const auto no_cup = testing::run_activemap("place " + kScene + " --task blocks-into-cup --map " +
                                             (dir.path() / "map.json").string() + out);
  EXPECT_EQ(no_cup.status, 1);
  EXPECT_NE(no_cup.output.find("class cup"), std::string::npos) << no_cup.output;
}

}  // namespace
}  // namespace activemap
