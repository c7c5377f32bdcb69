// Scene files: geometry out of range names the field and its line; object counts over
// the limit are refused before the objects are read; a FIFO is refused.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "activemap/hw/sim/scene_loader.hpp"
#include "common/temp_dir.hpp"

namespace activemap::hw::sim {
namespace {

std::string all_errors(const SceneLoadResult& r) {
  std::string s;
  for (const auto& e : r.errors) s += e.str() + "\n";
  return s;
}

TEST(SceneLimits, AHugeDeskIsAnErrorWithFileLineAndField) {
  testing::TempDir dir;
  const auto f = dir.write("s.yaml", "desk:\n  size: [1e30, 0.8]\n  centre: [0.4, 0.0]\nobjects: []\n");
  const auto r = load_scene(f);
  ASSERT_FALSE(r.scene);
  const std::string e = all_errors(r);
  EXPECT_NE(e.find(f.string() + ":2: desk.size: each extent must be at most 100 m, found 1e+30 m"), std::string::npos)
      << e;
}

TEST(SceneLimits, ObjectsFarAwayOrHugeNameTheirField) {
  testing::TempDir dir;
  const auto f = dir.write("s.yaml",
                           "desk:\n  size: [0.6, 0.8]\n  centre: [0.4, 0.0]\nobjects:\n"
                           "  - name: cup\n    class: cup\n    shape: cuboid\n    position: [1e12, 0]\n"
                           "    size: [0.1, 0.1, 1e9]\n");
  const std::string e = all_errors(load_scene(f));
  EXPECT_NE(e.find(":8: objects[0] (cup).position: each coordinate must be at most 100 m"), std::string::npos) << e;
  EXPECT_NE(e.find(":9: objects[0] (cup).size: each extent must be at most 10 m"), std::string::npos) << e;
}

TEST(SceneLimits, TooManyObjectsAreRefusedUpFront) {
  testing::TempDir dir;
  std::string text = "desk:\n  size: [0.6, 0.8]\n  centre: [0.4, 0.0]\nobjects:\n";
  for (int i = 0; i < 1001; ++i) text += "  - {name: o" + std::to_string(i) + ", class: box}\n";
  const std::string e = all_errors(load_scene(dir.write("s.yaml", text)));
  EXPECT_NE(e.find("objects: 1001 objects, more than the limit of 1000"), std::string::npos) << e;
}

TEST(SceneLimits, AFifoIsRefusedNamingIt) {
  testing::TempDir dir;
  const auto fifo = dir.path() / "scene.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = all_errors(load_scene(fifo));
  EXPECT_NE(e.find(fifo.string() + ": not a regular file: expected a file, found a FIFO"), std::string::npos) << e;
}

}  // namespace
}  // namespace activemap::hw::sim
