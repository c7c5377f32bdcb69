// activemap map --tum ... --truth FILE: the real excerpt mapped with its ground-truth poses
// and with tracked poses (aligned to the ground truth by the trajectory) is scored against
// tests/data/tum_fr1_xyz_truth.yaml in metrics.json; bad truth files, and tracked poses
// without a ground-truth trajectory, are bad input (exit 2) before any mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace activemap::testing {
namespace {

const std::filesystem::path kTum =
    std::filesystem::path(ACTIVEMAP_SHARED_DATA_DIR) / "rgbd/tum_fr1_xyz_37f";
const std::string kTruth = (source_dir() / "tests/data/tum_fr1_xyz_truth.yaml").string();

nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

// The checks both runs share: matched objects with finite, positive 3D IoU.
void expect_scored(const nlohmann::json& m, const std::string& output) {
  ASSERT_TRUE(m.contains("mean")) << m.dump(2);
  EXPECT_GE(m["mean"]["matched"].get<int>(), 2) << m.dump(2) << output;
  const double iou = m["mean"]["iou3d"].get<double>();
  EXPECT_TRUE(std::isfinite(iou));
  EXPECT_GT(iou, 0.0);
  EXPECT_LE(iou, 1.0);
  int matched = 0;
  for (const auto& r : m["objects"]) {
    if (!r["matched"].get<bool>()) continue;
    ++matched;
    EXPECT_TRUE(std::isfinite(r["iou3d"].get<double>())) << r.dump();
    EXPECT_GT(r["iou3d"].get<double>(), 0.0) << r.dump();
    EXPECT_LT(r["cde_cm"].get<double>(), 10.0) << r.dump();  // within the match gate
  }
  EXPECT_EQ(matched, m["mean"]["matched"].get<int>());
  EXPECT_EQ(m["truth"], kTruth);
}

TEST(MapTruth, GroundTruthPosesScoreTheMapWithoutAlignment) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  TempDir dir;
  const auto r =
      run_activemap("map --tum " + kTum.string() + " --detector onnx --poses groundtruth --truth " +
                    kTruth + " --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("truth alignment: none (groundtruth poses)"), std::string::npos)
      << r.output;
  const auto m = read_json(dir.path() / "metrics.json");
  expect_scored(m, r.output);
  EXPECT_EQ(m["alignment"]["kind"], "none");
  EXPECT_EQ(m["alignment"]["poses"], "groundtruth");
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "metrics.md"));
  EXPECT_EQ(read_json(dir.path() / "run.json")["config"]["truth"], kTruth);
}

TEST(MapTruth, TrackedPosesAreAlignedToTheGroundTruthBeforeScoring) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  TempDir dir;
  const auto r = run_activemap("map --tum " + kTum.string() + " --detector onnx --truth " + kTruth +
                               " --out " + dir.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("truth alignment: se3 from"), std::string::npos) << r.output;
  const auto m = read_json(dir.path() / "metrics.json");
  expect_scored(m, r.output);
  const auto& a = m["alignment"];
  EXPECT_EQ(a["kind"], "se3");
  EXPECT_EQ(a["poses"], "tracked");
  EXPECT_GE(a["pairs"].get<int>(), 10);
  EXPECT_LT(a["ate_rmse_m"].get<double>(), 0.03);  // the tracker on fr1_xyz: about a centimetre
  ASSERT_EQ(a["T_truth_world_row_major"].size(), 16u);
  // The tracked map's world is the first camera's: the alignment is that camera's pose in
  // the truth frame, about 1.6 m up and turned.
  const auto& T = a["T_truth_world_row_major"];
  EXPECT_GT(T[11].get<double>(), 1.0);
  EXPECT_NEAR(T[15].get<double>(), 1.0, 1e-12);
}

// Writes `text` as truth.yaml and runs map on it; the exit status and the output.
CommandResult map_with_truth(const TempDir& dir, const std::string& text,
                             const std::string& more = "") {
  const auto file = dir.write("truth.yaml", text);
  return run_activemap("map --tum " + kTum.string() + " --detector onnx --truth " + file.string() +
                       more + " --out " + (dir.path() / "out").string());
}

TEST(MapTruth, ABadTruthFileIsBadInputNamingTheObject) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  TempDir dir;
  const std::string head = "objects:\n  - name: kb\n    class: keyboard\n";
  const struct {
    std::string text, says;
  } cases[] = {
      {head + "    shape: cuboid\n    centre: [1, 0, 0.8]\n    yaw_deg: 0\n",
       "objects[0] (kb): missing field 'size'"},
      {head + "    shape: cone\n    centre: [1, 0, 0.8]\n    size: [0.4, 0.1, 0.03]\n",
       "objects[0] (kb): shape: unknown shape 'cone'"},
      {head + "    shape: cuboid\n    centre: [1, 0, 0.8]\n    yaw_deg: 0\n    size: [0.4, -0.1, "
              "0.03]\n",
       "objects[0] (kb): size[1]"},
      {head + "    shape: cuboid\n    centre: [1, .nan, 0.8]\n    yaw_deg: 0\n    size: [0.4, 0.1, "
              "0.03]\n",
       "objects[0] (kb): centre[1]: not a finite number"},
      {"objects: []\n", "no objects"},
      {"objects: [\n", "YAML syntax error"},
  };
  for (const auto& c : cases) {
    const auto r = map_with_truth(dir, c.text);
    EXPECT_EQ(r.status, 2) << c.text << r.output;
    EXPECT_NE(r.output.find("activemap map: --truth " + (dir.path() / "truth.yaml").string()),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.says << "\n" << r.output;
  }
  EXPECT_EQ(run_activemap("map --tum " + kTum.string() +
                          " --detector onnx --truth /nonexistent.yaml --out " +
                          (dir.path() / "out").string())
                .status,
            2);
  // --truth is for recorded input: a scene has its own truth.
  EXPECT_EQ(run_activemap("map --scene assets/scenes/default.yaml --truth " + kTruth + " --out " +
                          (dir.path() / "out").string())
                .status,
            2);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "map.json"));
}

TEST(MapTruth, TrackedPosesWithoutAGroundTruthTrajectoryAreBadInput) {
  if (!std::filesystem::exists(kTum)) GTEST_SKIP() << "no shared data";
  TempDir dir;
  const auto bare = dir.path() / "bare";
  std::filesystem::create_directories(bare);
  for (const char* f : {"rgb", "depth", "rgb.txt", "depth.txt"})
    std::filesystem::create_symlink(kTum / f, bare / f);
  const auto r =
      run_activemap("map --tum " + bare.string() + " --intrinsics fr1 --detector onnx --truth " +
                    kTruth + " --out " + (dir.path() / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no ground-truth trajectory (groundtruth.txt)"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out" / "map.json"));
}

}  // namespace
}  // namespace activemap::testing
