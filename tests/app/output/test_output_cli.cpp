// The command line's side of issue 19: a re-run replaces the previous set whole (stale files
// gone), an existing folder given as `ar --out` is the folder of ar.mp4, and a scene without
// an arm: section gets the documented default arm.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace {
namespace fs = std::filesystem;
using activemap::testing::run_activemap;

int count_stages(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".partial-") != std::string::npos) ++n;
  return n;
}

TEST(OutputCli, ARerunReplacesTheWholeSetAndNamesTheFinalFolder) {
  activemap::testing::TempDir dir;
  const fs::path out = dir.path() / "views";
  const std::string cmd =
      "-q render --scene assets/scenes/default.yaml --views init --out " + out.string();
  ASSERT_EQ(run_activemap(cmd).status, 0);
  std::ofstream(out / "stale.txt") << "from an older run\n";
  const auto r = run_activemap(cmd + " --seed 7");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "stale.txt"));
  EXPECT_TRUE(fs::exists(out / "view_03" / "rgb.png"));
  EXPECT_EQ(r.output.find(".partial-"), std::string::npos)
      << r.output;  // messages name the final folder
  EXPECT_NE(r.output.find("wrote 4 views to " + out.string()), std::string::npos) << r.output;
  EXPECT_EQ(count_stages(dir.path()), 0);
}

TEST(OutputCli, AnExistingFolderAsArOutIsTheVideosFolder) {
  activemap::testing::TempDir dir;
  const fs::path run = dir.path() / "run";
  ASSERT_EQ(
      run_activemap("-q map --scene assets/scenes/default.yaml --views init --no-noise --out " +
                    run.string())
          .status,
      0);
  const auto r = run_activemap(
      "-q ar --run " + run.string() +
      " --model assets/models/glb/kenney/vehicle-truck-red.glb --drop \"0.35 0.15 0.2\" "
      "--frames 4 --out " +
      run.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(run / "ar.mp4") || fs::exists(run / "ar.avi"));
  EXPECT_TRUE(fs::exists(run / "ar_sheet.png"));
  EXPECT_TRUE(fs::exists(run / "map.json"));  // the run's own files stay
  std::ifstream in(run / "run.json");
  const std::string run_json((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(run_json.find("\"command\": \"map\""), std::string::npos)
      << "ar must not take over map's run.json";
  EXPECT_EQ(count_stages(run), 0);
  EXPECT_EQ(count_stages(dir.path()), 0);
}

TEST(OutputCli, ASceneWithoutAnArmSectionGetsTheDefaultArm) {
  activemap::testing::TempDir dir;
  std::ifstream in("assets/scenes/default.yaml");
  const std::string scene((std::istreambuf_iterator<char>(in)), {});
  // Drop the arm: block (its indented and blank lines, up to the next top-level key).
  std::string no_arm;
  std::istringstream lines(scene);
  bool in_arm = false;
  for (std::string line; std::getline(lines, line);) {
    if (line == "arm:") in_arm = true;
    else if (in_arm && !line.empty() && line[0] != ' ') in_arm = false;
    if (!in_arm) no_arm += line + "\n";
  }
  ASSERT_EQ(no_arm.find("\narm:"), std::string::npos);
  const auto file = dir.write("no_arm.yaml", no_arm);
  EXPECT_EQ(run_activemap("scene check --quiet " + file.string()).status, 0);
  const auto r =
      run_activemap("-q arm --scene " + file.string() + " --view \"0.3 0.1 0.4 0.45 0 0\"");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("joints (deg)"), std::string::npos) << r.output;
}

}  // namespace
