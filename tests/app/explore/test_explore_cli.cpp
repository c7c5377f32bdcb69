// activemap explore / bench as a user runs them: a short exploration of a small scene
// (two NBV steps), the files it writes and their numbers; bad input exits with 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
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
  EXPECT_EQ(res["arm_hits"].get<double>(), 0.0) << "the map's collision scene kept the arm off the true objects";

  // The run repeats from its own run.json, and a flag beside --config wins.
  const auto again = dir.path() / "again";
  const CommandResult r2 = run("explore --config " + (out / "run.json").string() + " --out " + again.string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  EXPECT_EQ(read_json(again / "metrics.json"), metrics);
  EXPECT_EQ(read_json(again / "run.json")["config"], run_json["config"]);
  const auto shorter = dir.path() / "shorter";
  const CommandResult r3 =
      run("explore --config " + (out / "run.json").string() + " --steps 1 --out " + shorter.string());
  ASSERT_EQ(r3.status, 0) << r3.output;
  EXPECT_EQ(read_json(shorter / "views.json")["views"].size(), 5u);
}

TEST(ExploreCli, ABadConfigFileIsBadInputWithItsLine) {
  activemap::testing::TempDir dir;
  const auto bad = dir.write("c.yaml", "scene: assets/scenes/paper/scene1.yaml\nexploration:\n  stepz: 2\n");
  const CommandResult r = run("explore --config " + bad.string() + " --out " + (dir.path() / "x").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("c.yaml:3: stepz: unknown key"), std::string::npos) << r.output;
  const auto nan = dir.write("n.yaml", "scene: assets/scenes/paper/scene1.yaml\nexploration: {frame_spacing_m: .nan}\n");
  EXPECT_EQ(run("explore --config " + nan.string() + " --out " + (dir.path() / "x").string()).status, 2);
  EXPECT_EQ(run("explore --config /no/such.yaml --out " + (dir.path() / "x").string()).status, 2);
  EXPECT_EQ(run("bench --config " + bad.string() + " --out " + (dir.path() / "x").string()).status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "x"));
}

// The bench runs each exploration in-process in a forked worker: its run folder, log and
// config, and the table.
TEST(ExploreCli, ABenchOfOneRunWritesItsTableAndTheRunsFolder) {
  activemap::testing::TempDir dir;
  const auto out = dir.path() / "bench";
  const CommandResult r = run("bench --scenes assets/scenes/paper/scene1.yaml --strategies init --seeds 1 --jobs 1 "
                              "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto run_dir = out / "runs" / "scene1_init_s1";
  for (const char* f : {"log.txt", "run.json", "map.json", "metrics.json"})
    EXPECT_TRUE(std::filesystem::exists(run_dir / f)) << f;
  const auto run_json = read_json(run_dir / "run.json");
  EXPECT_EQ(run_json["config"]["exploration"]["strategy"], "init");
  EXPECT_EQ(run_json["argv"][2], "explore");
  EXPECT_EQ(run_json["argv"][3], "--config") << "the command that repeats the run";
  EXPECT_EQ(run_json["config"]["scene"], "assets/scenes/paper/scene1.yaml");
  std::ifstream csv(out / "table.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(row.rfind("scene1,init,1,", 0), 0u) << row;
  EXPECT_NE(row.find(",ok,"), std::string::npos) << row;
  EXPECT_EQ(read_json(out / "run.json")["config"]["seeds"], 1);
}

// The default desk's milk carton stands in its far corner, where every init view cuts it
// (no object from a box at the image border, SPEC 2.2). Without leads the object strategy
// (SPEC 4, --no-leads) never looks there; following its lead (the default since issue 17), the first NBV step takes
// it in whole and maps it.
TEST(ExploreCli, TheObjectStrategyFollowsALeadToTheMilkCartonTheInitViewsCut) {
  activemap::testing::TempDir dir;
  const auto with = dir.path() / "leads", without = dir.path() / "no_leads";
  const std::string common = "explore --scene assets/scenes/default.yaml --strategy object --steps 1 --seed 1 --out ";
  const CommandResult a = run(common + with.string());  // leads: the default
  ASSERT_EQ(a.status, 0) << a.output;
  const CommandResult b = run(common + without.string() + " --no-leads");  // SPEC 4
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

namespace {
std::vector<std::vector<std::string>> read_csv_rows(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

// The object history (issue 17): after every view a row per true object; the keyframes
// that observed it never fall; the last rows are the final metrics; the degraded objects
// in run.json, metrics.json and metrics.md follow the rule (final more than 0.05 below the best).
TEST(ExploreCli, TheObjectHistoryHasEveryTrueObjectAfterEveryViewAndEndsAtTheFinalMetrics) {
  activemap::testing::TempDir dir;
  const auto out = dir.path() / "run";
  const CommandResult r = run("explore --scene assets/scenes/paper/scene1.yaml --strategy object --steps 1 --seed 1 "
                              "--out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "object_history.png"));
  const auto rows = read_csv_rows(out / "object_history.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "view", "object", "class", "keyframes", "iou3d", "iou2d"}));
  const auto metrics = read_json(out / "metrics.json");
  const auto views = read_json(out / "views.json")["views"];
  const size_t n_obj = metrics["objects"].size();
  ASSERT_EQ(n_obj, 4u);
  ASSERT_EQ(rows.size(), 1 + views.size() * n_obj) << "a row per true object after every view";
  std::map<std::string, int> last_keyframes;
  std::map<std::string, double> best, last;
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u);
    const size_t view = (i - 1) / n_obj;
    EXPECT_EQ(std::stoul(rows[i][1]), view);
    EXPECT_EQ(std::stoi(rows[i][0]), views[view]["step"].get<int>());
    EXPECT_EQ(rows[i][2], metrics["objects"][(i - 1) % n_obj]["name"]);
    const std::string& name = rows[i][2];
    const int k = std::stoi(rows[i][4]);
    const double iou3d = std::stod(rows[i][5]);
    EXPECT_GE(k, last_keyframes[name]) << name << " at view " << view;
    last_keyframes[name] = k;
    EXPECT_EQ(k == 0, iou3d == 0.0) << "a missed object has no keyframes and no IoU";
    best[name] = std::max(best[name], iou3d);
    last[name] = iou3d;
  }
  int degraded = 0;
  for (const auto& o : metrics["objects"]) {
    const std::string name = o["name"];
    EXPECT_NEAR(last[name], o["iou3d"].get<double>(), 1e-4) << name << ": the last row is the final map's";
    EXPECT_GT(last_keyframes[name], 0) << name << " is in plain view on scene 1";
    degraded += last[name] < best[name] - 0.05;
  }
  const auto res = read_json(out / "run.json")["results"];
  EXPECT_EQ(res["objects"].get<double>(), 4.0);
  EXPECT_EQ(res["degraded"].get<double>(), degraded);
  EXPECT_EQ(metrics["degraded"].get<int>(), degraded);
  EXPECT_EQ(metrics["degraded_objects"].size(), static_cast<size_t>(degraded));
  std::ifstream md(out / "metrics.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(std::to_string(degraded) + " of 4 objects degraded"), std::string::npos) << text;
}
