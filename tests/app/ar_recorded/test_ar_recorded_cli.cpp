// activemap ar --tum on the TUM fr1_xyz excerpt: the map built from the same frames
// (tracked poses, FastestDet), a tank placed on the table at a pixel of the first frame
// and one dropped onto it; both end resting on the fitted table plane (map written beside
// the video), upright along its normal; the video reopens with one frame per input frame;
// the frame log and the contact sheet come out. Bad pixels (outside the image, no depth,
// not the table) and bad options exit 2 with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

using activemap::testing::run_activemap;
using activemap::testing::TempDir;
namespace slam = activemap::slam;

namespace {
const std::string kTank = "assets/models/glb/tank/warfare_tank.glb";
const std::string kTum = std::string(ACTIVEMAP_SHARED_DATA_DIR) + "/rgbd/tum_fr1_xyz_37f";
// Pixels of the first frame (1305031102.175304.png): the bare table right of the monitor's
// foot, behind the keyboard; the table in front of the keyboard; no depth (a hole on the
// monitor's foot); the monitor's screen (0.25 m and more above the table).
const std::string kTablePixel = "500 318";
const std::string kTablePixel2 = "300 450";
const std::string kNoDepthPixel = "340 290";
const std::string kScreenPixel = "450 200";

nlohmann::json read_json(const std::filesystem::path& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

int frames_in_video(const std::filesystem::path& f) {
  cv::VideoCapture cap(f.string());
  if (!cap.isOpened()) return -1;
  int n = 0;
  cv::Mat m;
  while (cap.read(m)) {
    EXPECT_EQ(m.cols, 640);
    EXPECT_EQ(m.rows, 480);
    ++n;
  }
  return n;
}

// A map of nothing but a table plane (the recording's world is its groundtruth frame: any
// plane will do for the bad-input checks, which come before physics).
std::filesystem::path write_table_map(const TempDir& tmp) {
  slam::ObjectMap map;
  map.table.normal = Eigen::Vector3d(0, 0, 1);
  map.table.d = -0.7;
  const auto f = tmp.path() / "table.json";
  slam::write_object_map(f, map);
  return f;
}
}  // namespace

TEST(ArRecorded, TanksOnTheTableRestOnTheFittedPlaneOneFramePerInputFrame) {
  TempDir tmp;
  const auto out = tmp.path() / "ar.mp4";
  const int frames = 12;
  const auto r =
      run_activemap("ar --tum " + kTum + " --max-frames " + std::to_string(frames) + " --model " +
                    kTank + " --size 0.1 --place-on-table \"" + kTablePixel +
                    "\" --drop-on-table \"" + kTablePixel2 + " 0.05\" --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The fitted table plane, as the run used it (normal up, towards the camera).
  const slam::ObjectMap map = slam::read_object_map(tmp.path() / "ar_map.json");
  const slam::TablePlane& t = map.table;
  ASSERT_NEAR(t.normal.norm(), 1.0, 1e-9);
  const nlohmann::json j = read_json(tmp.path() / "run.json");
  const nlohmann::json& res = j.at("results");
  // Neither starts inside a map object (which the physics would push it out of).
  EXPECT_EQ(r.output.find("starts inside map object"), std::string::npos) << r.output;
  for (const std::string body : {"body1_place", "body2_drop"}) {
    SCOPED_TRACE(body);
    // The body frame is the bottom centre of the model: on the plane when it rests upright.
    const Eigen::Vector3d p(res.at(body + "_final_x_m").get<double>(),
                            res.at(body + "_final_y_m").get<double>(),
                            res.at(body + "_final_z_m").get<double>());
    EXPECT_LT(std::abs(t.height_at(p)), 0.01) << r.output;
    EXPECT_LT(std::abs(res.at(body + "_final_lowest_point_m").get<double>()), 0.01) << r.output;
    EXPECT_LT(res.at(body + "_final_tilt_deg").get<double>(), 5.0) << r.output;
    EXPECT_EQ(res.at(body + "_touched_desk").get<double>(), 1.0);
  }
  // The dropped one started 5 cm above the table and fell along minus the normal.
  const Eigen::Vector3d s(res.at("body2_drop_start_x_m").get<double>(),
                          res.at("body2_drop_start_y_m").get<double>(),
                          res.at("body2_drop_start_z_m").get<double>());
  EXPECT_NEAR(t.height_at(s), 0.05, 1e-6);
  // One video frame per input frame; the frame log has one row per frame with its AR time.
  EXPECT_EQ(frames_in_video(out), frames);
  EXPECT_EQ(res.at("frames").get<double>(), frames);
  EXPECT_GT(res.at("ar_ms_per_frame_mean").get<double>(), 0.0);
  EXPECT_GT(res.at("ar_ms_first_frame").get<double>(), 0.0);
  std::ifstream csv(tmp.path() / "ar_frames.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(
      line.rfind("frame,timestamp_s,pose,physics_dt_s,physics_ms,composite_ms,ar_ms,visible_px", 0),
      0u);
  int visible_frames = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; k < 8; ++k) std::getline(ss, cell, ',');
    if (std::stoi(cell) > 0) ++visible_frames;
  }
  EXPECT_EQ(rows, frames);
  EXPECT_GT(visible_frames, frames / 2);  // the tanks are in view
  const cv::Mat sheet = cv::imread((tmp.path() / "ar_sheet.png").string());
  EXPECT_EQ(sheet.cols, 4 * 320 + 5 * 4);
  EXPECT_EQ(j.at("config").at("occlusion"), "depth");
  EXPECT_EQ(j.at("config").at("poses"), "tracked");

  // Again with the map just written (--map, as `map --tum` writes it) and the map's solids
  // as occluders: the same world, so the placed tank starts and ends at the same point.
  const auto out2 = tmp.path() / "again" / "m.mp4";
  const auto r2 = run_activemap("ar --tum " + kTum + " --max-frames " + std::to_string(frames) +
                                " --map " + (tmp.path() / "ar_map.json").string() + " --model " + kTank +
                                " --size 0.1 --place-on-table \"" + kTablePixel +
                                "\" --occlusion map --out " + out2.string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  const nlohmann::json res2 = read_json(tmp.path() / "again" / "run.json").at("results");
  for (const char* axis : {"x", "y", "z"})
    EXPECT_NEAR(res2.at(std::string("body1_place_final_") + axis + "_m").get<double>(),
                res.at(std::string("body1_place_final_") + axis + "_m").get<double>(), 0.01);
  EXPECT_EQ(frames_in_video(out2), frames);
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "again" / "m_map.json"));  // given, not built
}

TEST(ArRecorded, BadPixelsAndOptionsExitTwo) {
  TempDir tmp;
  const auto map = write_table_map(tmp);
  const std::string base = "ar --tum " + kTum + " --max-frames 2 --poses groundtruth --map " +
                           map.string() + " --model " + kTank + " --out " +
                           (tmp.path() / "ar.mp4").string();
  auto r = run_activemap(base + " --place-on-table \"700 100\"");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("outside the first frame"), std::string::npos) << r.output;
  r = run_activemap(base + " --place-on-table \"-1 10\"");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run_activemap(base + " --drop-on-table \"" + kNoDepthPixel + " 0.1\"");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("has no depth"), std::string::npos) << r.output;
  r = run_activemap(base + " --place-on-table \"320\"");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--place-on-table"), std::string::npos) << r.output;
  r = run_activemap(base + " --place-on-table \"" + kTablePixel + "\" --occlusion sometimes");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run_activemap(base + " --poses arm --place-on-table \"" + kTablePixel + "\"");
  EXPECT_EQ(r.status, 2) << r.output;
  r = run_activemap("ar --tum " + tmp.path().string() + "/nothing --model " + kTank +
                    " --place-on-table \"1 1\" --out " + (tmp.path() / "ar.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;
  r = run_activemap("ar --scene assets/scenes/default.yaml --map " + map.string() + " --model " +
                    kTank + " --place-on-table \"1 1\" --out " + (tmp.path() / "ar.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;  // --place-on-table needs --tum (CLI11)
  EXPECT_FALSE(std::filesystem::exists(tmp.path() / "ar.mp4"));
}

TEST(ArRecorded, APixelThatIsNotTheTableExitsTwo) {
  // The fitted map (ground-truth poses, FastestDet), the screen of the monitor: far above the
  // table.
  TempDir tmp;
  const auto r = run_activemap("ar --tum " + kTum + " --max-frames 6 --poses groundtruth --model " +
                               kTank + " --place-on-table \"" + kScreenPixel + "\" --out " +
                               (tmp.path() / "ar.mp4").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("not the table"), std::string::npos) << r.output;
}
