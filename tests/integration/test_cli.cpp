// The activemap binary as a user runs it: help, exit statuses, files written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
using Result = activemap::testing::CommandResult;
Result run(const std::string& args) { return activemap::testing::run_activemap(args); }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(Cli, HelpListsTheSubcommands) {
  const Result r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"scene", "render", "arm"}) EXPECT_NE(r.output.find(s), std::string::npos) << s;
  for (const char* sub : {"render --help", "scene check --help", "arm --help"}) {
    const Result h = run(sub);
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.output.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, BadArgumentsExitWithStatusTwo) {
  EXPECT_EQ(run("no-such-command").status, 2);
  EXPECT_EQ(run("render --scene assets/scenes/default.yaml --camera \"1 2 x\" --out /tmp/x").status, 2);
  EXPECT_EQ(run("render --scene assets/scenes/default.yaml --out /tmp/x").status, 2);  // no view given
  EXPECT_EQ(run("render --scene /no/such.yaml --views init --out /tmp/x").status, 2);
}

TEST(Cli, SceneCheckPrintsFileAndLineForEachProblem) {
  activemap::testing::TempDir dir;
  const auto bad = dir.write("bad.yaml",
                             "desk: {size: [0.6, 0.8], centre: [0.4, 0]}\n"
                             "objects:\n"
                             "  - {name: a, class: cup, shape: cylinder, position: [0.3, 0.0], size: [0.08, 0.08, 0.1]}\n"
                             "  - {name: b, class: box, shape: cuboid, position: [0.31, 0.0], size: [0.1, 0.1, 0.1]}\n"
                             "  - {name: c, class: box, shape: cuboid, position: [0.5, 0.2], size: [0.1, 0.1, 0.1], hue: 3}\n");
  const Result r = run("scene check " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(bad.string() + ":4: error: object 'b' overlaps object 'a'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(bad.string() + ":5: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown key 'hue'"), std::string::npos) << r.output;
  const Result ok = run("scene check assets/scenes/default.yaml");
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("observer (given): eye [0.700, 0.950, 0.780]"), std::string::npos) << ok.output;
}

TEST(Cli, RenderInitViewsWritesFourCompleteViews) {
  activemap::testing::TempDir dir;
  const Result r = run("render --scene assets/scenes/default.yaml --views init --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (int i = 0; i < 4; ++i) {
    const auto v = dir.path() / ("view_0" + std::to_string(i));
    for (const char* f : {"rgb.png", "depth.png", "ids.png", "detections.txt", "gt.json"})
      EXPECT_TRUE(std::filesystem::exists(v / f)) << v / f;
    std::istringstream lines(slurp(v / "detections.txt"));
    std::string cls;
    double score, x1, y1, x2, y2;
    int n = 0;
    while (lines >> cls >> score >> x1 >> y1 >> x2 >> y2) {
      EXPECT_LT(x1, x2);
      EXPECT_LT(y1, y2);
      EXPECT_GT(score, 0.0);
      ++n;
    }
    EXPECT_GE(n, 3) << "view " << i << " sees too few objects";
    const auto gt = nlohmann::json::parse(slurp(v / "gt.json"));
    EXPECT_EQ(gt["objects"].size(), 6u);
    EXPECT_EQ(gt["camera"]["width"], 640);
  }
  const auto run_json = nlohmann::json::parse(slurp(dir.path() / "run.json"));
  EXPECT_EQ(run_json["command"], "render");
  // No temporary files left behind.
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Cli, RenderWithExplicitCameraPose) {
  activemap::testing::TempDir dir;
  // Camera 0.6 m above the desk centre looking straight down: roll 180 deg turns the
  // OpenCV z axis (forward) from world +z to world -z.
  const Result r = run("render --scene assets/scenes/default.yaml --camera \"0.4 0 0.6 180 0 90\" --no-noise --out " +
                       dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto gt = nlohmann::json::parse(slurp(dir.path() / "gt.json"));
  EXPECT_NEAR(gt["camera"]["T_world_camera"]["position"][2].get<double>(), 0.6, 1e-9);
  EXPECT_NEAR(gt["camera"]["T_world_camera"]["matrix_row_major"][10].get<double>(), -1.0, 1e-9);
}

TEST(Cli, MapOnTheSimulatorWritesTheMapAndMetricsAgainstTheTruth) {
  activemap::testing::TempDir dir;
  const Result r = run("map --scene assets/scenes/paper/scene1.yaml --views init --seed 2 --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"map.json", "map.glb", "overlay.png", "metrics.json", "metrics.md", "run.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  const auto metrics = nlohmann::json::parse(slurp(dir.path() / "metrics.json"));
  ASSERT_EQ(metrics["objects"].size(), 4u);  // the scene's four true objects
  // Seen whole from the init views with ground-truth poses, the objects found are good.
  EXPECT_GE(metrics["mean"]["iou3d"].get<double>(), 0.45);
  EXPECT_LE(metrics["mean"]["cde_cm"].get<double>(), 2.0);
  for (const auto& o : metrics["objects"])
    for (const char* k : {"name", "class", "shape", "iou3d", "iou2d", "cde_cm", "yae_deg"}) EXPECT_TRUE(o.contains(k)) << k;
  const auto map = nlohmann::json::parse(slurp(dir.path() / "map.json"));
  EXPECT_GE(map["objects"].size(), 3u);
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(Cli, MapInputMistakesExitWithStatusTwo) {
  activemap::testing::TempDir dir;
  EXPECT_EQ(run("map --out " + dir.path().string()).status, 2);  // neither --scene nor --tum
  EXPECT_EQ(run("map --scene assets/scenes/default.yaml --views spiral --out " + dir.path().string()).status, 2);
  const std::filesystem::path tum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_desk_9f";
  if (std::filesystem::exists(tum)) {  // a recorded folder needs a detection source
    EXPECT_EQ(run("map --tum " + tum.string() + " --out " + dir.path().string()).status, 2);
    EXPECT_EQ(run("map --tum " + tum.string() + " --detector /nonexistent.onnx --out " + dir.path().string()).status, 2);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "map.json"));
}

TEST(Cli, MapOnARecordedTumFolderWithTheOnnxDetector) {
  const std::filesystem::path tum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_desk_9f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  activemap::testing::TempDir dir;
  const Result r = run("map --tum " + tum.string() + " --detector onnx --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto map = nlohmann::json::parse(slurp(dir.path() / "map.json"));
  ASSERT_GE(map["objects"].size(), 1u) << r.output;  // a desk with a keyboard, books, a monitor...
  for (const auto& o : map["objects"]) {
    for (const auto& v : o["half_extents"]) EXPECT_GT(v.get<double>(), 0.0);
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "overlay.png"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "metrics.json"));  // no truth for the objects
}

// The issue-14 acceptance run: a recorded TUM folder mapped with its ground-truth poses
// writes what tracked poses write, and both find the desk's keyboard at about its size.
TEST(Cli, MapOnARecordedTumFolderWithGroundTruthPosesWritesWhatTrackedPosesWrite) {
  const std::filesystem::path tum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  activemap::testing::TempDir dir;
  const auto gt = dir.path() / "gt", tracked = dir.path() / "tracked";
  const Result a = run("map --tum " + tum.string() + " --detector onnx --poses groundtruth --out " + gt.string());
  ASSERT_EQ(a.status, 0) << a.output;
  const Result b = run("map --tum " + tum.string() + " --detector onnx --poses tracked --out " + tracked.string());
  ASSERT_EQ(b.status, 0) << b.output;
  const auto files = [](const std::filesystem::path& d) {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(d)) names.insert(e.path().filename().string());
    return names;
  };
  EXPECT_EQ(files(gt), files(tracked));
  EXPECT_EQ(files(gt), (std::set<std::string>{"map.json", "map.glb", "overlay.png", "run.json"}));
  const auto run_json = nlohmann::json::parse(slurp(gt / "run.json"));
  EXPECT_EQ(run_json["config"]["poses"], "groundtruth");
  const auto keyboard_length = [](const std::filesystem::path& d) {
    const auto map = nlohmann::json::parse(slurp(d / "map.json"));
    for (const auto& o : map["objects"])
      if (o["class"] == "keyboard")
        return 2.0 * std::max(o["half_extents"][0].get<double>(), o["half_extents"][1].get<double>());
    return 0.0;
  };
  const double l_gt = keyboard_length(gt), l_tracked = keyboard_length(tracked);
  EXPECT_GT(l_gt, 0.35) << a.output;  // a full-size keyboard is about 45 cm long
  EXPECT_LT(l_gt, 0.55) << a.output;
  EXPECT_NEAR(l_gt, l_tracked, 0.06);
}

TEST(Cli, PosesASourceDoesNotHaveAreBadInput) {
  const std::filesystem::path tum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  activemap::testing::TempDir dir;
  const std::string out = " --out " + (dir.path() / "out").string();
  const Result arm = run("map --tum " + tum.string() + " --detector onnx --poses arm" + out);
  EXPECT_EQ(arm.status, 2);
  EXPECT_NE(arm.output.find("no arm"), std::string::npos) << arm.output;
  EXPECT_EQ(run("map --tum " + tum.string() + " --detector onnx --poses gps" + out).status, 2);
  // The same folder without its groundtruth.txt.
  const auto bare = dir.path() / "bare";
  std::filesystem::create_directories(bare);
  for (const char* f : {"rgb", "depth", "rgb.txt", "depth.txt"}) std::filesystem::create_symlink(tum / f, bare / f);
  const Result gt = run("map --tum " + bare.string() + " --intrinsics fr1 --detector onnx --poses groundtruth" + out);
  EXPECT_EQ(gt.status, 2);
  EXPECT_NE(gt.output.find("groundtruth.txt"), std::string::npos) << gt.output;
  EXPECT_EQ(run("track --tum " + bare.string() + " --intrinsics fr1 --poses groundtruth" + out).status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "map.json"));
}

// The arm's FK alone as the poses: the odometry baseline, scored against the truth; no
// tracker, so no point map.
TEST(Cli, TrackWithArmPosesWritesTheFkTrajectoryAndItsError) {
  activemap::testing::TempDir dir;
  const Result r = run("track --scene assets/scenes/default.yaml --path init --frames 21 --poses arm --out " +
                       dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"trajectory.tum", "tracking.txt", "ate.json", "trajectory.png", "run.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "cloud.ply"));
  const auto ate = nlohmann::json::parse(slurp(dir.path() / "ate.json"));
  EXPECT_GT(ate["ate_unaligned_rmse_m"].get<double>(), 0.0);
  EXPECT_LT(ate["ate_unaligned_rmse_m"].get<double>(), 0.01) << "0.5 mrad encoders: a few mm";
}
