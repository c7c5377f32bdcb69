// activemap session end to end (issue 16) on a desk of two cups out of order: explore (init
// views only, to keep it short), sort-cups with the living map and two virtual models, the
// wrist camera re-observing each placed cup. Checked against what is known without the
// code under test: the simulator's final true poses (each placed cup's map pose within 1 cm,
// upright; no duplicate of it), the videos as OpenCV reads them back (the frame count the
// session reports, the camera sizes), the files of the run. Bad --task and --model exit 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/render/video_writer.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace activemap {
namespace {

const std::string kModel = " --model assets/models/glb/tank/warfare_tank.glb";

TEST(SessionCli, SortTwoCupsReobservedWithVideosOfTheWholeRun) {
  testing::TempDir dir;
  const auto out = dir.path() / "run";
  const auto r = testing::run_activemap("-q session --scene tests/data/session_two_cups.yaml --task sort-cups --steps 0 "
                                        "--fps 5" + kModel + kModel + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream f(out / "session.json");
  ASSERT_TRUE(f.good());
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_TRUE(j["task_success"].get<bool>());
  ASSERT_EQ(j["placed"].size(), 2u);
  for (const auto& p : j["placed"]) {
    ASSERT_TRUE(p.contains("position_error_m")) << p.dump();
    EXPECT_LT(p["position_error_m"].get<double>(), 0.01) << p.dump();
    EXPECT_EQ(p["duplicates"].get<int>(), 0) << p.dump();
  }
  const slam::ObjectMap before = slam::read_object_map(out / "map_before.json");
  const slam::ObjectMap after = slam::read_object_map(out / "map_after.json");
  EXPECT_EQ(after.objects.size(), before.objects.size()) << "moved, not duplicated";
  for (const auto& o : after.objects) {
    EXPECT_LT(std::abs(o.rpy.x()) + std::abs(o.rpy.y()), 3.0 * 3.14159265 / 180.0) << "upright";
  }
  const int frames = j["video_frames"].get<int>();
  EXPECT_GT(frames, 20);
  for (const auto& name : j["videos"]) {
    const render::VideoInfo v = render::read_video_info(out / name.get<std::string>());
    EXPECT_EQ(v.frames, frames) << name;
    EXPECT_EQ(v.size.width, 640) << name;
  }
  ASSERT_EQ(j["models"].size(), 2u);
  for (const char* file : {"wrist_sheet.png", "observer_sheet.png", "report.md", "run.json", "map_before.glb",
                           "map_after.glb", "explore/map.json", "explore/report.md"})
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
}

TEST(SessionCli, BadTaskOrModelExitsTwo) {
  testing::TempDir dir;
  const std::string out = " --out " + (dir.path() / "run").string();
  const auto task = testing::run_activemap("session --task juggle" + kModel + out);
  EXPECT_EQ(task.status, 2);
  EXPECT_NE(task.output.find("pick, blocks-into-cup, sort-cups, sort-bottles"), std::string::npos) << task.output;
  const auto model = testing::run_activemap("session --task sort-cups --model /nonexistent/model.glb" + out);
  EXPECT_EQ(model.status, 2);
  EXPECT_NE(model.output.find("/nonexistent/model.glb"), std::string::npos) << model.output;
  EXPECT_EQ(testing::run_activemap("session --task sort-cups" + out).status, 2) << "no --model";
  EXPECT_EQ(testing::run_activemap("session --task sort-cups --fps 0" + kModel + out).status, 2);
  EXPECT_EQ(testing::run_activemap("session --task sort-cups --drop \"0.4 0\"" + kModel + out).status, 2);
  EXPECT_EQ(testing::run_activemap("session --scene /nonexistent.yaml" + kModel + out).status, 2);
  if (!std::getenv("DISPLAY")) {
    const auto window = testing::run_activemap("session --window" + kModel + out);
    EXPECT_EQ(window.status, 2) << "--window without a display";
    EXPECT_NE(window.output.find("--window"), std::string::npos) << window.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "run" / "session.json"));
}

}  // namespace
}  // namespace activemap
