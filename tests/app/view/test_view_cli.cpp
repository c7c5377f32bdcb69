// activemap view end to end under xvfb-run (a virtual X server; skipped with a message only
// when xvfb-run is not installed): a scripted session on the default desk (noise off, a
// map with the red cup) pauses, drops the tank at a pixel that sees the desk, steps one
// frame, runs on and takes a screenshot. The tank comes to rest within 1 cm of the surface
// point under the clicked pixel (and that point is the desk point the test projected);
// the screenshot's HUD panel and the cup's label hold text; the frame index holds while
// paused and moves by one on a step. Without a display and with bad input: exit 2 and a
// message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "activemap/hw/sim/camera_path.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

using activemap::testing::run_activemap;
using activemap::testing::TempDir;
namespace slam = activemap::slam;

namespace {
const std::string kTank = "assets/models/glb/tank/warfare_tank.glb";
const std::string kScene = "assets/scenes/default.yaml";

bool have_xvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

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

nlohmann::json read_json(const std::filesystem::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

// view_frames.csv: column `name` of every row, by drawn frame.
std::vector<double> csv_column(const std::filesystem::path& f, const std::string& name) {
  std::ifstream in(f);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const size_t k = static_cast<size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string c;
    for (size_t i = 0; i <= k && std::getline(ls, c, ','); ++i) {
    }
    out.push_back(std::stod(c));
  }
  return out;
}

// Pixels of `bgr` inside rect whose colour is `c` (the HUD's text).
int pixels_of_colour(const cv::Mat& bgr, const cv::Rect& r, const cv::Vec3b& c) {
  int n = 0;
  const cv::Rect in = r & cv::Rect(0, 0, bgr.cols, bgr.rows);
  for (int y = in.y; y < in.y + in.height; ++y)
    for (int x = in.x; x < in.x + in.width; ++x) n += bgr.at<cv::Vec3b>(y, x) == c;
  return n;
}
}  // namespace

TEST(ViewCommand, ScriptedSessionDropsAtTheClickedSurfaceShowsTheHudAndPauseHoldsTheFrame) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  // The frame the script pauses on is the 5th (position 4): frames 0-4 are drawn in drawn
  // frames 0-4, the key at drawn frame 5 pauses before the next one is read.
  const auto scene = activemap::hw::sim::load_scene_or_throw(kScene);
  activemap::hw::sim::CameraPathOptions po;
  po.frames = 30;
  const auto path = activemap::hw::sim::camera_path(scene, "orbit", po);
  ASSERT_TRUE(path);
  const Eigen::Vector3d desk_point(0.24, 0.03, 0.0);  // free desk between the cup, the book and the block
  const auto uv = scene.camera.intrinsics.project((*path)[4].inverse() * desk_point);
  ASSERT_TRUE(uv && scene.camera.intrinsics.inside(*uv));
  const double u = std::round(uv->x()), v = std::round(uv->y());
  std::ostringstream script;
  script << "# the test's session\n"
         << "frame 5 key space\n"
         << "frame 8 click " << u << " " << v << "\n"
         << "frame 10 key n\n"
         << "frame 14 key space\n"
         << "frame 130 key s\n"
         << "frame 140 quit\n";
  tmp.write("events.txt", script.str());
  const auto out = tmp.path() / "out";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(ACTIVEMAP_BINARY) + " -q view --scene " +
                          kScene + " --map " + map.string() + " --model " + kTank +
                          " --no-noise --frames 30 --unpaced --window-size 800x480 --events " +
                          (tmp.path() / "events.txt").string() + " --out " + out.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;

  const nlohmann::json report = read_json(out / "view.json");
  EXPECT_EQ(report.at("drawn_frames").get<long>(), 140);
  ASSERT_EQ(report.at("bodies").size(), 1u) << report.dump(2);
  const nlohmann::json& body = report.at("bodies")[0];
  EXPECT_EQ(body.at("position").get<int>(), 4);
  EXPECT_EQ(body.at("surface").get<std::string>(), "depth");
  const Eigen::Vector3d surface(body.at("surface_m")[0].get<double>(), body.at("surface_m")[1].get<double>(),
                                body.at("surface_m")[2].get<double>());
  EXPECT_LT((surface - desk_point).norm(), 0.005) << surface.transpose();  // the pixel's centre is within 1/2 px
  ASSERT_TRUE(body.contains("final_m")) << body.dump();
  EXPECT_LT(body.at("final_distance_to_surface_m").get<double>(), 0.01) << body.dump();
  std::printf("the tank rests %.4f m from the clicked surface point, %.4f m from the desk point\n",
              body.at("final_distance_to_surface_m").get<double>(),
              (Eigen::Vector3d(body.at("final_m")[0].get<double>(), body.at("final_m")[1].get<double>(),
                               body.at("final_m")[2].get<double>()) - desk_point).norm());
  EXPECT_LT(body.at("final_speed_mps").get<double>(), 0.02) << body.dump();

  // Pause holds the frame; a step moves it by one; running again moves it every frame.
  const auto position = csv_column(out / "view_frames.csv", "position");
  const auto paused = csv_column(out / "view_frames.csv", "paused");
  ASSERT_EQ(position.size(), 140u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(position[i], i);
  for (int i = 5; i < 10; ++i) {
    EXPECT_EQ(position[i], 4) << i;
    EXPECT_EQ(paused[i], 1) << i;
  }
  for (int i = 10; i < 14; ++i) EXPECT_EQ(position[i], 5) << i;
  EXPECT_EQ(position[14], 6);
  EXPECT_EQ(paused[14], 0);
  // 30 frames, then looped from memory: drawn 14 shows frame 6, so drawn 37 frame 29 and drawn 38 frame 0 again.
  const auto loop = csv_column(out / "view_frames.csv", "loop");
  const auto cached = csv_column(out / "view_frames.csv", "cached");
  EXPECT_EQ(position[37], 29);
  EXPECT_EQ(loop[37], 1);
  EXPECT_EQ(position[38], 0);
  EXPECT_EQ(loop[38], 2);
  EXPECT_EQ(cached[38], 1);

  // The screenshot: the window's size, the HUD panel and the cup's label hold their text.
  ASSERT_EQ(report.at("screenshots").size(), 1u);
  const nlohmann::json& shot = report.at("screenshots")[0];
  const cv::Mat png = cv::imread(shot.at("file").get<std::string>());
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 800);
  EXPECT_EQ(png.rows, 480);
  bool panel = false, label = false;
  for (const auto& b : shot.at("hud")) {
    const cv::Rect rect(b.at("x").get<int>(), b.at("y").get<int>(), b.at("width").get<int>(), b.at("height").get<int>());
    if (b.at("kind") == "panel") {
      panel = true;
      EXPECT_GT(pixels_of_colour(png, rect, {255, 255, 255}), 400) << "HUD panel without text";
      EXPECT_NE(b.at("text").get<std::string>().find("sim:default.yaml"), std::string::npos);
    }
    if (b.at("kind") == "label" && b.at("object_id") == 1) {
      label = true;
      EXPECT_EQ(b.at("text").get<std::string>(), "cup 8.0x8.0x10.0 cm");
      EXPECT_GT(pixels_of_colour(png, rect, {120, 255, 255}), 60) << "cup label without text";
    }
  }
  EXPECT_TRUE(panel);
  EXPECT_TRUE(label);
  // Outside the HUD and the image's letterbox (80 px bars at 800x480): black.
  EXPECT_EQ(png.at<cv::Vec3b>(240, 10), cv::Vec3b(0, 0, 0));
}

TEST(ViewCommand, NoDisplayAndBadInputExitTwoWithAMessage) {
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const std::string base = "view --scene " + kScene + " --map " + map.string() + " --model " + kTank;
  {
    const std::string cmd = "env -u DISPLAY " + std::string(ACTIVEMAP_BINARY) + " " + base + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string output;
    char buf[4096];
    for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
    const int s = pclose(p);
    EXPECT_EQ(WEXITSTATUS(s), 2) << output;
    EXPECT_NE(output.find("activemap view: no display"), std::string::npos) << output;
    EXPECT_NE(output.find("xvfb-run"), std::string::npos) << output;
  }
  tmp.write("bad.txt", "frame 3 click 10 20\nframe 4 key ctrl\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--events " + (tmp.path() / "bad.txt").string(), "bad.txt:2: unknown key \"ctrl\""},
      {"--events " + (tmp.path() / "none.txt").string(), "--events: expected an existing file, found "},
      {"--window-size 800", "--window-size \"800\""},
      {"--occlusion sometimes", "--occlusion must be map, depth or none"},
      {"--size 0", "--size: expected a finite number in (0, 2] m, found '0'"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = run_activemap(base + " " + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << args << "\n" << r.output;
  }
  const auto no_model = run_activemap("view --scene " + kScene);
  EXPECT_EQ(no_model.status, 2) << no_model.output;
}

TEST(ViewCommand, RightClickPushesTheNearestModelAndMCyclesTheModels) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  TempDir tmp;
  const auto map = write_cup_map(tmp);
  const auto scene = activemap::hw::sim::load_scene_or_throw(kScene);
  activemap::hw::sim::CameraPathOptions po;
  po.frames = 30;
  const auto path = activemap::hw::sim::camera_path(scene, "orbit", po);
  ASSERT_TRUE(path);
  const auto& K = scene.camera.intrinsics;
  auto pixel = [&](size_t frame, const Eigen::Vector3d& p) {
    const auto uv = K.project((*path)[frame].inverse() * p);
    EXPECT_TRUE(uv && K.inside(*uv)) << p.transpose() << " not in view of frame " << frame;
    return uv ? Eigen::Vector2d(std::round(uv->x()), std::round(uv->y())) : Eigen::Vector2d(0, 0);
  };
  // Paused at frame 2 (drawn 3): the tank at P1, then (m) the railgun tank at P2, 15 cm
  // away; run; paused again at drawn 60 (frame 54 - 30 = 24): a right click on P1 pushes
  // the tank there, the railgun stays.
  // P2: a free desk point in view of frame 2 (40 px inside the image), at least 15 cm from
  // P1 and clear of every object (its half diagonal + 9 cm).
  const Eigen::Vector3d p1(0.24, 0.03, 0.0);
  std::optional<Eigen::Vector3d> found;
  for (double x = 0.10; x <= 0.60 && !found; x += 0.02)
    for (double y = -0.30; y <= 0.30 && !found; y += 0.02) {
      const Eigen::Vector3d q(x, y, 0.0);
      const auto uv = K.project((*path)[2].inverse() * q);
      if (!uv || uv->x() < 40 || uv->y() < 40 || uv->x() > K.width - 40 || uv->y() > K.height - 40) continue;
      if ((q - p1).norm() < 0.15) continue;
      bool clear = true;
      for (const auto& o : scene.objects)
        clear = clear && (q.head<2>() - o.position).norm() > 0.5 * o.size.head<2>().norm() + 0.09;
      if (clear) found = q;
    }
  ASSERT_TRUE(found) << "no free desk point in view";
  const Eigen::Vector3d p2 = *found;
  const Eigen::Vector2d a = pixel(2, p1), b = pixel(2, p2), push = pixel(24, p1);
  std::ostringstream script;
  script << "frame 3 key space\nframe 5 click " << a.x() << " " << a.y() << "\nframe 6 key m\nframe 7 click " << b.x()
         << " " << b.y() << "\nframe 8 key space\nframe 60 key space\nframe 62 right-click " << push.x() << " "
         << push.y() << "\nframe 63 key space\nframe 160 quit\n";
  tmp.write("events.txt", script.str());
  const auto out = tmp.path() / "out";
  const std::string cmd = "xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(ACTIVEMAP_BINARY) +
                          " -q view --scene " + kScene + " --map " + map.string() + " --model " + kTank +
                          " --model assets/models/glb/tank/railgun_tank.glb --no-noise --frames 30 --unpaced --events " +
                          (tmp.path() / "events.txt").string() + " --out " + out.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << output;
  const nlohmann::json bodies = read_json(out / "view.json").at("bodies");
  ASSERT_EQ(bodies.size(), 2u) << bodies.dump(2);
  EXPECT_EQ(bodies[0].at("model"), "warfare_tank");
  EXPECT_EQ(bodies[1].at("model"), "railgun_tank");
  const double pushed = bodies[0].at("final_distance_to_surface_m").get<double>();
  const double still = bodies[1].at("final_distance_to_surface_m").get<double>();
  std::printf("pushed tank: %.4f m from its drop point; the other: %.4f m\n", pushed, still);
  EXPECT_GT(pushed, 0.01) << bodies.dump(2);
  EXPECT_LT(still, 0.01) << bodies.dump(2);
  EXPECT_LT(bodies[0].at("final_speed_mps").get<double>(), 0.02);  // at rest again
}

// --prepare: the first pass (render, map) runs before the window opens, with a progress
// line; every drawn frame then comes from memory (loop 2 on) with the map the pass built.
// A source that cannot be kept is refused with exit 2.
TEST(ViewCommand, PrepareRunsTheFirstPassBeforeTheWindowAndLoopsFromMemory) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  TempDir tmp;
  const auto out = tmp.path() / "out";
  const std::string base = "xvfb-run -a " + std::string(ACTIVEMAP_BINARY) + " -q view --scene " + kScene +
                           " --model " + kTank + " --no-noise --frames 20 --unpaced --max-draws 30";
  auto run = [](const std::string& cmd, std::string* output) {
    FILE* p = popen((cmd + " 2>&1").c_str(), "r");
    char buf[4096];
    for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output->append(buf, n);
    const int s = pclose(p);
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  std::string output;
  ASSERT_EQ(run(base + " --prepare --out " + out.string(), &output), 0) << output;
  EXPECT_NE(output.find("view: preparing frame 20/20"), std::string::npos) << output;
  EXPECT_NE(output.find("view: prepared 20 frames"), std::string::npos) << output;
  const nlohmann::json report = read_json(out / "view.json");
  EXPECT_TRUE(report.at("prepared").get<bool>());
  EXPECT_GT(report.at("prepare_s").get<double>(), 0.0);
  EXPECT_EQ(report.at("drawn_frames").get<long>(), 30);
  EXPECT_EQ(report.at("cached_frames_drawn").get<long>(), 30);
  EXPECT_GT(report.at("map_objects").get<size_t>(), 0u) << "the first pass mapped nothing";
  const auto cached = csv_column(out / "view_frames.csv", "cached");
  const auto loop = csv_column(out / "view_frames.csv", "loop");
  const auto position = csv_column(out / "view_frames.csv", "position");
  ASSERT_EQ(cached.size(), 30u);
  for (size_t k = 0; k < cached.size(); ++k) {
    EXPECT_EQ(cached[k], 1.0) << k;
    EXPECT_EQ(loop[k], k < 20 ? 2.0 : 3.0) << k;
    EXPECT_EQ(position[k], static_cast<double>(k % 20)) << k;
  }
  std::string refused;
  EXPECT_EQ(run(base + " --prepare --cache-frames 5 --out " + (tmp.path() / "no").string(), &refused), 2) << refused;
  EXPECT_NE(refused.find("activemap view: --prepare needs a source of known length within --cache-frames (5)"),
            std::string::npos)
      << refused;
}
