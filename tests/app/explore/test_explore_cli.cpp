// activemap explore / bench as a user runs them: a short exploration of a small scene
// (two NBV steps), the files it writes and their numbers; bad input exits with 2.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
using activemap::testing::CommandResult;
CommandResult run(const std::string& args) { return activemap::testing::run_activemap(args); }

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}
}  // namespace

TEST(ExploreCli, BadInputExitsWithStatusTwo) {
  activemap::testing::TempDir dir;
  const std::string out = " --out " + (dir.path() / "x").string();
  EXPECT_EQ(run("explore --scene /no/such.yaml --strategy object" + out).status, 2);
  EXPECT_EQ(run("explore --scene assets/scenes/paper/scene1.yaml --strategy greedy" + out).status, 2);
  EXPECT_EQ(run("explore --scene assets/scenes/paper/scene1.yaml --steps -1" + out).status, 2);
  EXPECT_EQ(run("explore --scene assets/scenes/paper/scene1.yaml --travel-scale -0.1" + out).status, 2);
  EXPECT_EQ(run("explore --strategy object" + out).status, 2);  // no scene
  EXPECT_EQ(run("bench --scenes /no/such/folder" + out).status, 2);
  EXPECT_EQ(run("bench --scenes assets/scenes/paper --strategies init,greedy" + out).status, 2);
}

TEST(ExploreCli, TwoCoverageStepsOnASmallSceneWriteTheRunFolder) {
  activemap::testing::TempDir dir;
  const auto out = dir.path() / "run";
  const CommandResult r = run("explore --scene assets/scenes/paper/scene1.yaml --strategy coverage --steps 2 --seed 2 "
                       "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("step 2/2"), std::string::npos) << r.output;
  for (const char* f : {"map.json", "map.glb", "overlay.png", "metrics.json", "metrics.md", "trajectory.tum",
                        "views.json", "report.md", "top_view.png", "entropy.png", "run.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const auto views = read_json(out / "views.json");
  ASSERT_EQ(views["views"].size(), 6u);  // four init views and two steps
  EXPECT_EQ(views["views"][0]["kind"], "init");
  EXPECT_EQ(views["views"][5]["step"], 2);
  const auto run_json = read_json(out / "run.json");
  const auto& res = run_json["results"];
  EXPECT_EQ(res["views"].get<double>(), 6.0);
  EXPECT_GT(res["path_m"].get<double>(), 0.3);
  EXPECT_LT(res["path_m"].get<double>(), 10.0);
  EXPECT_GE(res["iou3d"].get<double>(), 0.0);
  EXPECT_LE(res["iou3d"].get<double>(), 1.0);
  EXPECT_GT(res["iou2d"].get<double>(), 0.2);  // four objects in plain view: most are found
  EXPECT_LT(res["tracked_position_rms_m"].get<double>(), 0.02);
  const auto metrics = read_json(out / "metrics.json");
  EXPECT_EQ(metrics["objects"].size(), 4u);
}

// The default desk's milk carton stands in its far corner, where every init view cuts it
// (no object from a box at the image border, SPEC 2.2). Without leads the object strategy
// (SPEC 4, the default) never looks there; following its lead (--leads), the first NBV step takes it in whole and maps it.
TEST(ExploreCli, TheObjectStrategyFollowsALeadToTheMilkCartonTheInitViewsCut) {
  activemap::testing::TempDir dir;
  const auto with = dir.path() / "leads", without = dir.path() / "no_leads";
  const std::string common = "explore --scene assets/scenes/default.yaml --strategy object --steps 1 --seed 1 --out ";
  const CommandResult a = run(common + with.string() + " --leads");
  ASSERT_EQ(a.status, 0) << a.output;
  const CommandResult b = run(common + without.string());  // SPEC 4: no leads
  ASSERT_EQ(b.status, 0) << b.output;
  const auto milk_matched = [](const std::filesystem::path& out) {
    const nlohmann::json metrics = read_json(out / "metrics.json");
    for (const auto& o : metrics["objects"])
      if (o["name"] == "milk") return o["matched"].get<bool>();
    ADD_FAILURE() << "no milk in " << out;
    return false;
  };
  EXPECT_TRUE(milk_matched(with));
  EXPECT_FALSE(milk_matched(without));
  const auto views = read_json(with / "views.json")["views"];
  ASSERT_EQ(views.size(), 5u);
  EXPECT_FALSE(views[4]["leads"].empty()) << "the NBV view takes in a lead";
  const auto plain = read_json(without / "views.json")["views"];
  ASSERT_EQ(plain.size(), 5u);
  EXPECT_TRUE(plain[4]["leads"].empty());
}
