// activemap track and map on ROS 1 bags: a bag of simulator frames tracked end to end
// (trajectory, and with --groundtruth the errors), the shared TUM excerpts as bags (skipped
// without ../shared/data), and bad bags exiting 2 with a message naming the problem.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "activemap/hw/replay/rosbag_writer.hpp"
#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/hw/replay/tum_frame_source.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "common/run_activemap.hpp"
#include "common/synthetic_bag.hpp"
#include "common/temp_dir.hpp"

using namespace activemap;
namespace at = activemap::testing;

namespace {

int count_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = 0;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') ++n;
  return n;
}

// The first `frames` frames of the default scene's orbit (4 deg apart, no arm prior) as a bag,
// and their true poses as a TUM trajectory.
void write_sim_bag(const std::filesystem::path& bag, const std::filesystem::path& truth,
                   int frames) {
  const auto scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) /
                                                  "assets/scenes/default.yaml");
  hw::replay::SimSequenceOptions so;
  so.frames = 90;
  so.prior = false;
  hw::replay::SimSequence seq(scene, so);
  std::vector<slam::RgbdFrame> out;
  std::vector<slam::eval::StampedPose> poses;
  for (int i = 0; i < frames; ++i) {
    hw::FrameRead r = seq.next();
    ASSERT_TRUE(r.ok()) << r.why;
    r.frame.timestamp += 10.0;  // bag times must be positive
    poses.push_back({r.frame.timestamp, seq.path()[static_cast<size_t>(i)]});
    out.push_back(r.frame);
  }
  at::write_bag(bag, out, {}, {"rgb8", "16UC1"});
  std::ofstream(truth) << hw::replay::tum_trajectory_text(poses);
}

// A TUM folder's frames as a bag (32FC1 depth: the folder's metres exactly).
void write_tum_bag(const std::filesystem::path& dir, const std::filesystem::path& bag) {
  auto src = hw::replay::TumFrameSource::open(dir, {});
  ASSERT_TRUE(src) << src.why();
  std::vector<slam::RgbdFrame> frames;
  for (hw::FrameRead r = src->next(); r.kind != hw::FrameRead::Kind::kEnd; r = src->next()) {
    ASSERT_TRUE(r.ok()) << r.why;
    frames.push_back(r.frame);
  }
  at::write_bag(bag, frames, {}, {"rgb8", "32FC1"});
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(BagCli, TrackOnABagOfSimulatorFramesWritesItsTrajectoryAndWithGroundTruthItsErrors) {
  at::TempDir d;
  const auto bag = d.path() / "orbit.bag", truth = d.path() / "truth.tum";
  write_sim_bag(bag, truth, 15);
  if (HasFatalFailure()) return;
  const auto out = d.path() / "track";
  const auto r = at::run_activemap("track --bag " + bag.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count_lines(out / "trajectory.tum"), 15) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "tracking.txt"));
  EXPECT_FALSE(std::filesystem::exists(out / "ate.json"));  // a bag has no ground truth of its own
  EXPECT_EQ(read_json(out / "run.json")["config"]["source"], "bag:" + bag.string());
  const auto with_truth = d.path() / "track_gt";
  const auto g = at::run_activemap("track --bag " + bag.string() + " --groundtruth " +
                                   truth.string() + " --out " + with_truth.string());
  ASSERT_EQ(g.status, 0) << g.output;
  const auto ate = read_json(with_truth / "ate.json");
  EXPECT_LT(ate["ate_rmse_m"].get<double>(), 0.02) << ate.dump();
  // Ground-truth poses follow the file.
  const auto gt_poses = d.path() / "gt_poses";
  const auto p =
      at::run_activemap("track --bag " + bag.string() + " --groundtruth " + truth.string() +
                        " --poses groundtruth --max-frames 5 --out " + gt_poses.string());
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_EQ(count_lines(gt_poses / "trajectory.tum"), 5);
}

TEST(BagCli, BadBagsExitTwoNamingTheProblem) {
  at::TempDir d;
  const std::string out = " --out " + (d.path() / "run").string();
  auto expect_bad = [&](const std::string& args, const std::string& words) {
    const auto r = at::run_activemap(args + out);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(words), std::string::npos) << args << "\n" << r.output;
  };
  expect_bad("track --bag " + (d.path() / "none.bag").string(), "none.bag: no such file");
  const auto good = d.path() / "good.bag";
  at::write_synthetic_bag(good);
  const auto cut = d.path() / "truncated.bag";
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(good) / 2);
  expect_bad("track --bag " + cut.string(), "truncated");
  expect_bad("track --bag " + good.string() + " --depth-topic /camera/depth_registered/image_raw",
             "no depth topic /camera/depth_registered/image_raw; the bag has /camera/depth/image "
             "(sensor_msgs/Image, 4 "
             "messages)");
  at::SyntheticBag b;
  b.frames = 2;
  auto frames = at::synthetic_frames(b);
  {
    auto w = hw::replay::RosbagWriter::create(d.path() / "depth8.bag");
    ASSERT_TRUE(w) << w.why();
    const hw::replay::RosbagTopics t;
    for (const auto& f : frames) {
      hw::replay::RosImage depth8 = hw::replay::ros_from_bgr(f.bgr, "mono8", f.timestamp);
      depth8.encoding = "8UC1";
      ASSERT_TRUE(w->write(t.rgb, hw::replay::ros_from_bgr(f.bgr, "rgb8", f.timestamp)).ok());
      ASSERT_TRUE(w->write(t.depth, depth8).ok());
      ASSERT_TRUE(
          w->write(t.info, hw::replay::ros_from_camera(f.K, f.distortion, f.timestamp)).ok());
    }
    ASSERT_TRUE(w->close().ok());
  }
  expect_bad("track --bag " + (d.path() / "depth8.bag").string(), "encoding '8UC1'");
  expect_bad("map --bag " + (d.path() / "depth8.bag").string() + " --detector onnx",
             "encoding '8UC1'");
  expect_bad("track --bag " + good.string() + " --poses groundtruth",
             "a bag holds no ground truth");
  expect_bad("map --bag " + good.string() + " --detector onnx --poses groundtruth",
             "a bag holds no ground truth");
  expect_bad("track --bag " + good.string() + " --groundtruth " + (d.path() / "none.tum").string(),
             "none.tum: no such file");
  expect_bad("track --bag " + good.string() + " --poses arm", "has no arm");
  expect_bad("track --bag " + good.string() + " --intrinsics fr9", "--intrinsics");
  expect_bad("map --bag " + good.string(), "give either --detector");
  // Options that need --bag, or exclude it.
  EXPECT_EQ(at::run_activemap("track --tum . --rgb-topic /x" + out).status, 2);
  EXPECT_EQ(at::run_activemap("track --bag " + good.string() + " --tum ." + out).status, 2);
  EXPECT_EQ(
      at::run_activemap("track --scene assets/scenes/default.yaml --path orbit --stride 2" + out)
          .status,
      2);
}

TEST(BagCli, TheTumExcerptAsABagTracksLikeTheFolder) {
  const std::filesystem::path tum =
      std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  at::TempDir d;
  const auto bag = d.path() / "fr1_xyz.bag";
  write_tum_bag(tum, bag);
  if (HasFatalFailure()) return;
  const auto a = d.path() / "bag", b = d.path() / "folder", c = d.path() / "bag_rs";
  const std::string gt = " --groundtruth " + (tum / "groundtruth.txt").string();
  const auto rb = at::run_activemap("track --bag " + bag.string() + gt + " --out " + a.string());
  ASSERT_EQ(rb.status, 0) << rb.output;
  const auto rc = at::run_activemap("track --bag " + bag.string() + gt +
                                    " --rolling-shutter 0.016 --out " + c.string());
  ASSERT_EQ(rc.status, 0) << rc.output;
  const auto rf = at::run_activemap("track --tum " + tum.string() + " --out " + b.string());
  ASSERT_EQ(rf.status, 0) << rf.output;
  EXPECT_EQ(count_lines(a / "trajectory.tum"), count_lines(b / "trajectory.tum"));
  const double ate_bag = read_json(a / "ate.json")["ate_rmse_m"].get<double>();
  const double ate_folder = read_json(b / "ate.json")["ate_rmse_m"].get<double>();
  const double ate_bag_rs = read_json(c / "ate.json")["ate_rmse_m"].get<double>();
  std::printf(
      "fr1_xyz_37f: ATE %.2f mm as a bag (global shutter), %.2f mm as a bag with --rolling-shutter "
      "0.016, "
      "%.2f mm as the folder\n",
      ate_bag * 1e3, ate_bag_rs * 1e3, ate_folder * 1e3);
  // The same frames, intrinsics and distortion (the camera info written from the folder's fr1
  // calibration); with the folder's 16 ms rolling shutter the same trajectory (timestamps
  // only rounded to the nanosecond), taken as global-shutter a little worse.
  EXPECT_NEAR(ate_bag_rs, ate_folder, 1e-4);
  EXPECT_EQ(read_text(c / "trajectory.tum"), read_text(b / "trajectory.tum"));
  EXPECT_LT(ate_bag, 0.03);
}

TEST(BagCli, MapOnTheTumDeskExcerptAsABag) {
  const std::filesystem::path tum =
      std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_desk_9f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  at::TempDir d;
  const auto bag = d.path() / "fr1_desk.bag";
  write_tum_bag(tum, bag);
  if (HasFatalFailure()) return;
  const auto out = d.path() / "map";
  const auto r = at::run_activemap("map --bag " + bag.string() + " --detector onnx --groundtruth " +
                                   (tum / "groundtruth.txt").string() +
                                   " --poses groundtruth --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "map.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "overlay.png"));
  EXPECT_EQ(read_json(out / "run.json")["config"]["source"], "bag:" + bag.string());
}

TEST(BagCli, ArOverTheTumExcerptAsABag) {
  // The AR application over a bag's frames: the map from the same frames, a model placed on
  // the table through the first frame's depth, one video frame per input frame.
  const std::filesystem::path tum = std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";
  if (!std::filesystem::exists(tum)) GTEST_SKIP() << "no shared data";
  at::TempDir d;
  const auto bag = d.path() / "fr1_xyz.bag";
  write_tum_bag(tum, bag);
  if (HasFatalFailure()) return;
  const auto video = d.path() / "ar.mp4";
  const auto r = at::run_activemap("ar --bag " + bag.string() +
                                   " --rolling-shutter 0.016 --max-frames 10 --model "
                                   "assets/models/glb/tank/warfare_tank.glb --size 0.1 --place-on-table \"500 318\" "
                                   "--out " + video.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("touched the table"), std::string::npos) << r.output;
  const auto run = read_json(d.path() / "run.json");
  EXPECT_EQ(run["config"]["source"].get<std::string>().rfind("bag:", 0), 0u) << run.dump();
  // Without --groundtruth a bag has no ground-truth poses: exit 2.
  const auto g = at::run_activemap("ar --bag " + bag.string() + " --poses groundtruth --model "
                                   "assets/models/glb/tank/warfare_tank.glb --out " + (d.path() / "g.mp4").string());
  EXPECT_EQ(g.status, 2) << g.output;
}
