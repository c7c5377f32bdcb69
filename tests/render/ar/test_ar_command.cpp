// activemap ar end to end: the default desk, a map with the red cup (its true solid), the
// warfare tank. A tank dropped onto the cup's rim hits the cup and comes to rest on the
// desk; a fixed one stays where it was put; the video reopens with the frames written
// and the contact sheet holds 8 tiles; bad input exits 2 with a message; --window runs
// under xvfb-run and fails clearly without a display.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "activemap/render/video_writer.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

using activemap::testing::run_activemap;
using activemap::testing::TempDir;
namespace slam = activemap::slam;

namespace {
const std::string kTank = "assets/models/glb/tank/warfare_tank.glb";
const std::string kScene = "assets/scenes/default.yaml";

// The default scene's red cup: a cylinder 8 cm wide, 10 cm tall at (0.33, 0.12) on the desk (z = 0).
std::filesystem::path write_cup_map(const TempDir& tmp) {
  slam::ObjectMap map;
  slam::MapObject cup;
  cup.id = 1;
  cup.class_name = "cup";
  cup.shape = slam::ObjectShape::cylinder;
  cup.centre = {0.33, 0.12, 0.05};
  cup.half_extents = {0.04, 0.04, 0.05};
  cup.observations = 4;
  map.objects.push_back(cup);
  const auto file = tmp.path() / "map.json";
  slam::write_object_map(file, map);
  return file;
}

nlohmann::json results(const std::filesystem::path& run_json) {
  std::ifstream in(run_json);
  return nlohmann::json::parse(in).at("results");
}

// A shell command line (stdout + stderr) and its exit status.
activemap::testing::CommandResult run_shell(const std::string& cmd) {
  activemap::testing::CommandResult r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int s = pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

std::string base_args(const std::filesystem::path& map) {
  return "ar --scene " + kScene + " --map " + map.string() + " --model " + kTank + " --no-noise ";
}
}  // namespace

TEST(ArCommand, DroppedTankHitsTheCupAndComesToRestOnTheDesk) {
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const auto out = tmp.path() / "ar.mp4";
  const auto r = run_activemap("-q " + base_args(map) + "--drop \"0.35 0.135 0.17\" --fixed \"0.28 0.05 0.22\" " +
                               "--frames 48 --fps 16 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("body1_drop: hit a map object, touched the desk"), std::string::npos) << r.output;
  const nlohmann::json res = results(tmp.path() / "run.json");
  EXPECT_EQ(res.at("body1_drop_hit_map_object").get<double>(), 1.0);
  EXPECT_LT(std::abs(res.at("body1_drop_final_lowest_point_m").get<double>()), 0.003) << r.output;  // on the desk
  EXPECT_EQ(res.at("body1_drop_final_on_map_object").get<double>(), 0.0) << r.output;  // slid off the cup
  EXPECT_LT(res.at("body1_drop_final_speed_mps").get<double>(), 0.05) << r.output;  // at rest
  EXPECT_NEAR(res.at("body2_fixed_final_lowest_point_m").get<double>(), 0.22, 1e-3);  // fixed in space
  EXPECT_EQ(res.at("body2_fixed_hit_map_object").get<double>(), 0.0);
  // The frame loop's end-to-end time (the camera renders ahead): at least the composite's.
  EXPECT_NE(r.output.find(" fps, video and window included)"), std::string::npos) << r.output;
  std::ifstream run_json(tmp.path() / "run.json");
  const nlohmann::json timings = nlohmann::json::parse(run_json).at("timings_s");
  EXPECT_GE(timings.at("mean_frame_end_to_end").get<double>(), timings.at("mean_frame_composite").get<double>());

  const auto info = activemap::render::read_video_info(out);
  EXPECT_EQ(info.frames, 48);
  EXPECT_EQ(info.size, cv::Size(640, 480));
  const cv::Mat sheet = cv::imread((tmp.path() / "ar_sheet.png").string());
  ASSERT_FALSE(sheet.empty());
  EXPECT_EQ(sheet.cols, 4 * 320 + 5 * 4);
  EXPECT_EQ(sheet.rows, 2 * 240 + 3 * 4);
}

TEST(ArCommand, ReplaysARunFoldersTrajectoryWithSensorDepthOcclusion) {
  TempDir tmp;
  const auto run = tmp.path() / "run";
  std::filesystem::create_directories(run);
  std::filesystem::rename(write_cup_map(tmp), run / "map.json");
  tmp.write("run/run.json", R"({"command": "map", "argv": ["activemap", "map", "--scene", ")" + kScene + R"("]})");
  // Four camera poses looking at the cup from the arm's side (TUM: t tx ty tz qx qy qz qw).
  std::string tum;
  for (int i = 0; i < 4; ++i) {
    slam::Isometry3 T;
    ASSERT_TRUE(slam::camera_look_at({0.0, 0.02 * i, 0.35}, {0.33, 0.12, 0.05}, &T));
    const Eigen::Quaterniond q(T.linear());
    tum += std::to_string(i * 0.1) + " " + std::to_string(T.translation().x()) + " " +
           std::to_string(T.translation().y()) + " " + std::to_string(T.translation().z()) + " " +
           std::to_string(q.x()) + " " + std::to_string(q.y()) + " " + std::to_string(q.z()) + " " +
           std::to_string(q.w()) + "\n";
  }
  tmp.write("run/trajectory.tum", tum);
  const auto out = run / "ar.mp4";  // beside the map's run.json, which must stay the map's
  const auto r = run_activemap("-q ar --run " + run.string() + " --model " + kTank +
                               " --fixed \"0.33 0.12 0.12\" --path run --frames 4 --occlusion depth --wireframe"
                               " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(activemap::render::read_video_info(out).frames, 4);
  std::ifstream in(run / "run.json");
  EXPECT_EQ(nlohmann::json::parse(in).at("command"), "map");
  // The fixed tank hovers 2 cm above the cup's top (0.10 m).
  EXPECT_NE(r.output.find("lowest point 0.120 m above the desk"), std::string::npos) << r.output;
  // Without the trajectory: a clear error.
  std::filesystem::remove(run / "trajectory.tum");
  const auto bad = run_activemap("ar --run " + run.string() + " --model " + kTank +
                                 " --fixed \"0.3 0.1 0.2\" --path run --frames 2 --out " + (tmp.path() / "x.mp4").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("trajectory.tum"), std::string::npos) << bad.output;
}

TEST(ArCommand, BadInputExitsTwoWithAMessage) {
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const std::string out = " --out " + (tmp.path() / "ar.mp4").string();
  auto r = run_activemap(base_args(map) + "--drop \"0.3 0.1\"" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--drop"), std::string::npos) << r.output;
  r = run_activemap(base_args(map) + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("at least one --drop"), std::string::npos) << r.output;
  r = run_activemap("ar --scene " + kScene + " --map " + map.string() + " --model " + tmp.path().string() +
                    "/none.glb --drop \"0.3 0.1 0.2\"" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
  const auto broken = tmp.write("broken.glb", "glTF not really");
  r = run_activemap("ar --scene " + kScene + " --map " + map.string() + " --model " + broken.string() +
                    " --drop \"0.3 0.1 0.2\"" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("broken.glb"), std::string::npos) << r.output;
  r = run_activemap("ar --run " + tmp.path().string() + "/nothing --model " + kTank + " --drop \"0.3 0.1 0.2\"" + out);
  EXPECT_EQ(r.status, 2);
  r = run_activemap(base_args(map) + "--drop \"0.3 0.1 0.2\" --occlusion sometimes" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "ar.mp4"));
}

TEST(ArCommand, WindowWithoutADisplayIsAClearError) {
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const auto r = run_shell("env -u DISPLAY " + std::string(ACTIVEMAP_BINARY) + " " + base_args(map) +
                           "--drop \"0.3 0.1 0.2\" --frames 2 --window --out " + (tmp.path() / "w.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("xvfb-run"), std::string::npos) << r.output;
}

TEST(ArCommand, WindowShowsTheFramesUnderXvfb) {
  if (run_shell("command -v xvfb-run").status != 0)
    GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const auto r = run_shell("xvfb-run -a -s '-screen 0 800x600x24' " + std::string(ACTIVEMAP_BINARY) + " " +
                           base_args(map) + "--drop \"0.3 0.1 0.2\" --frames 3 --window --out " +
                           (tmp.path() / "w.mp4").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(activemap::render::read_video_info(tmp.path() / "w.mp4").frames, 3);
}
