// activemap grasp on paper scene 1 with a hand-made map holding two of its four objects at
// their true poses: the book (15 cm across its narrow side) is too wide for the 12.2 cm
// gripper, the can is picked, the box and the cup are not in the map. So the success rate
// is exactly 1 / 4 per trial, and grasp.json says why for each object.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/standing_object.hpp"
#include "common/temp_dir.hpp"

namespace activemap {
namespace {


const nlohmann::json* find_object(const nlohmann::json& j, const std::string& name) {
  for (const auto& o : j["objects"])
    if (o["name"] == name) return &o;
  return nullptr;
}

TEST(GraspCli, HandMadeMapOfSceneOne) {
  testing::TempDir dir;
  slam::ObjectMap map;
  map.objects = {test::standing_object(1, "book", slam::ObjectShape::cuboid, 0.368, 0.119, 10, {0.15, 0.21, 0.03}),
                 test::standing_object(2, "can", slam::ObjectShape::cylinder, 0.257, -0.160, 0, {0.066, 0.066, 0.12})};
  slam::write_object_map(dir.path() / "map.json", map);
  const auto out = dir.path() / "run";
  const auto r = testing::run_activemap("-q grasp --scene assets/scenes/paper/scene1.yaml --map " +
                                        (dir.path() / "map.json").string() + " --trials 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream f(out / "grasp.json");
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["trials"], 2);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 0.25);
  ASSERT_EQ(j["objects"].size(), 4u);
  const auto* can = find_object(j, "can1");
  ASSERT_NE(can, nullptr);
  EXPECT_EQ((*can)["class"], "can");
  EXPECT_EQ((*can)["successes"], 2);
  EXPECT_EQ((*can)["failures"], 0);
  const auto* book = find_object(j, "book1");
  ASSERT_NE(book, nullptr);
  EXPECT_EQ((*book)["failures"], 2);
  EXPECT_FALSE((*book)["fits_gripper"].get<bool>());
  EXPECT_NE((*book)["reasons"][0]["reason"].get<std::string>().find("too wide"), std::string::npos);
  const auto* cup = find_object(j, "cup1");
  ASSERT_NE(cup, nullptr);
  EXPECT_NE((*cup)["reasons"][0]["reason"].get<std::string>().find("not in the map"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out / "grasp.md"));
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
}

TEST(GraspCli, BadInputExitsTwo) {
  testing::TempDir dir;
  const std::string scene = "--scene assets/scenes/paper/scene1.yaml";
  const std::string out = " --out " + (dir.path() / "run").string();
  EXPECT_EQ(testing::run_activemap("grasp " + scene + out).status, 2);  // neither --map nor --explore
  EXPECT_EQ(testing::run_activemap("grasp " + scene + " --explore sideways" + out).status, 2);
  EXPECT_EQ(testing::run_activemap("grasp " + scene + " --map /nonexistent/map.json" + out).status, 2);
  const auto bad = dir.write("bad.json", "{\"objects\": 3}");
  EXPECT_EQ(testing::run_activemap("grasp " + scene + " --map " + bad.string() + out).status, 2);
  slam::write_object_map(dir.path() / "map.json", slam::ObjectMap{});
  EXPECT_EQ(testing::run_activemap("grasp " + scene + " --map " + (dir.path() / "map.json").string() +
                                   " --trials 0" + out).status,
            2);
  EXPECT_EQ(testing::run_activemap("grasp --scene /nonexistent.yaml --map x.json" + out).status, 2);
}

}  // namespace
}  // namespace activemap
