// A generated map of 1,000 tiny blocks on the default desk: grasp refuses it with the
// limit message at once (planning every pick against every object would run for hours),
// ar composites its default 120 frames over it; a device as --map is refused by name.
#include <gtest/gtest.h>

#include <string>

#include "activemap/slam/map/map_json.hpp"
#include "common/run_activemap.hpp"
#include "common/temp_dir.hpp"

namespace activemap {
namespace {

std::filesystem::path thousand_object_map(const testing::TempDir& dir) {
  slam::ObjectMap map;
  for (int i = 0; i < 1000; ++i) {
    slam::MapObject o;
    o.id = i + 1;
    o.class_name = "block";
    o.centre = {0.25 + 0.01 * (i / 40), -0.2 + 0.01 * (i % 40), 0.0025};  // a 25 x 40 grid, 1 cm apart
    o.half_extents = {0.002, 0.002, 0.0025};
    map.objects.push_back(o);
  }
  const auto file = dir.path() / "map.json";
  slam::write_object_map(file, map);
  return file;
}

TEST(LargeMaps, GraspRefusesAThousandObjectsWithTheLimit) {
  testing::TempDir dir;
  const auto map = thousand_object_map(dir);
  const auto r = testing::run_activemap("grasp --scene assets/scenes/default.yaml --map " + map.string() +
                                        " --out " + (dir.path() / "grasp").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("the map has 1000 objects, more than the limit of 100"), std::string::npos) << r.output;
}

TEST(LargeMaps, ArFinishesOverAThousandObjects) {
  testing::TempDir dir;
  const auto map = thousand_object_map(dir);
  const auto out = dir.path() / "ar" / "ar.mp4";
  const auto r = testing::run_activemap("ar --scene assets/scenes/default.yaml --map " + map.string() +
                                        " --model assets/models/glb/tank/warfare_tank.glb --drop \"0.345 0.15 0.17\""
                                        " --out " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1000 map objects, 120 frames"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out)) << r.output;
}

TEST(LargeMaps, ADeviceAsTheMapIsRefusedByName) {
  testing::TempDir dir;
  const auto r = testing::run_activemap("grasp --scene assets/scenes/default.yaml --map /dev/zero --out " +
                                        (dir.path() / "grasp").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("found /dev/zero: a device"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace activemap
