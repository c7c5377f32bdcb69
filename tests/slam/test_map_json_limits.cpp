// map.json's format, version, object count and field ranges: each bad file is one clear
// MapFormatError naming the file and the field.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "activemap/slam/map/map_json.hpp"
#include "common/temp_dir.hpp"

namespace activemap::slam {
namespace {

std::string object(const std::string& centre = "[0.4, 0, 0.05]", const std::string& extra = "") {
  return R"({"id": 1, "class": "cup", "shape": "cuboid", "centre": )" + centre +
         R"(, "rpy": [0, 0, 0], "half_extents": [0.05, 0.05, 0.05])" + extra + "}";
}

std::string map_error(const std::string& text) {
  try {
    object_map_from_json(text, "m.json");
  } catch (const MapFormatError& e) {
    return e.what();
  }
  return "";
}

TEST(MapJsonLimits, FormatAndVersionAreChecked) {
  EXPECT_EQ(map_error(R"({"format": "activemap.object_map", "version": 1, "objects": [)" + object() + "]}"), "");
  const std::string format = map_error(R"({"format": "something.else", "objects": []})");
  EXPECT_NE(format.find("m.json: 'format' must be \"activemap.object_map\", found \"something.else\""),
            std::string::npos)
      << format;
  const std::string version = map_error(R"({"format": "activemap.object_map", "version": 7, "objects": []})");
  EXPECT_NE(version.find("m.json: 'version' must be 1"), std::string::npos) << version;
  EXPECT_NE(version.find("found 7"), std::string::npos) << version;
}

TEST(MapJsonLimits, FieldsOutOfRangeNameTheField) {
  const std::string far = map_error(R"({"objects": [)" + object("[1e30, 0, 0]") + "]}");
  EXPECT_NE(far.find("m.json: objects[0]: 'centre' must lie within"), std::string::npos) << far;
  const std::string huge = map_error(R"({"objects": [{"id": 1, "class": "cup", "shape": "cuboid", "centre": [0, 0, 0],
      "rpy": [0, 0, 0], "half_extents": [1e30, 1, 1]}]})");
  EXPECT_NE(huge.find("objects[0]: half_extents must be at most"), std::string::npos) << huge;
  const std::string obs = map_error(R"({"objects": [)" + object("[0, 0, 0]", R"(, "observations": "many")") + "]}");
  EXPECT_NE(obs.find("objects[0]: 'observations' must be an integer"), std::string::npos) << obs;
  const std::string comp = map_error(R"({"objects": [)" + object("[0, 0, 0]", R"(, "completeness": 3)") + "]}");
  EXPECT_NE(comp.find("'completeness' must be a number in [0, 1]"), std::string::npos) << comp;
  const std::string id = map_error(R"({"objects": [{"id": 99999999999, "class": "cup"}]})");
  EXPECT_NE(id.find("objects[0]: 'id' must be an integer in [0, "), std::string::npos) << id;
  std::string cov = "[";
  for (int i = 0; i < 81; ++i) cov += i ? ", \"x\"" : "\"x\"";
  cov += "]";
  const std::string c = map_error(R"({"objects": [)" + object("[0, 0, 0]", ", \"covariance_row_major\": " + cov) + "]}");
  EXPECT_NE(c.find("covariance_row_major needs 81 numbers"), std::string::npos) << c;
  const std::string table = map_error(R"({"table_plane": {"normal": [0, 0, 1], "d": 1e300}, "objects": []})");
  EXPECT_NE(table.find("table_plane.d must be a finite number within"), std::string::npos) << table;
}

TEST(MapJsonLimits, ClassVotesAreACountUpToTheObservations) {
  const auto read = object_map_from_json(
      R"({"objects": [)" + object("[0, 0, 0]", R"(, "observations": 5, "class_votes": 3)") + "]}", "m.json");
  ASSERT_EQ(read.objects.size(), 1u);
  EXPECT_EQ(read.objects.front().class_votes, 3);
  const std::string more = map_error(R"({"objects": [)" + object("[0, 0, 0]", R"(, "observations": 2, "class_votes": 3)") + "]}");
  EXPECT_NE(more.find("objects[0]: 'class_votes' must be a count from 0 to 'observations' (2), found 3"),
            std::string::npos)
      << more;
  const std::string negative =
      map_error(R"({"objects": [)" + object("[0, 0, 0]", R"(, "observations": 2, "class_votes": -1)") + "]}");
  EXPECT_NE(negative.find("'class_votes' must be a count from 0"), std::string::npos) << negative;
  const std::string text =
      map_error(R"({"objects": [)" + object("[0, 0, 0]", R"(, "observations": 2, "class_votes": "two")") + "]}");
  EXPECT_NE(text.find("objects[0]: 'class_votes' must be an integer"), std::string::npos) << text;
}

TEST(MapJsonLimits, TooManyObjectsIsRefusedBeforeReadingThem) {
  std::string text = R"({"objects": [)";
  for (int i = 0; i < 10001; ++i) text += (i ? ", " : "") + std::string("{}");
  text += "]}";
  const std::string e = map_error(text);
  EXPECT_NE(e.find("m.json: 10001 objects, more than the limit of 10000"), std::string::npos) << e;
}

TEST(MapJsonLimits, DeepNestingIsRefused) {
  const std::string e = map_error(R"({"objects": [], "x": )" + std::string(100000, '[') + std::string(100000, ']') + "}");
  EXPECT_NE(e.find("nesting deeper than"), std::string::npos) << e;
}

TEST(MapJsonLimits, DevicesAndFifosAreRefusedNamingTheFile) {
  try {
    read_object_map("/dev/zero");
    ADD_FAILURE() << "read /dev/zero";
  } catch (const MapFormatError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos) << e.what();
  }
  testing::TempDir dir;
  const auto fifo = dir.path() / "map.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(read_object_map(fifo), MapFormatError);
}

}  // namespace
}  // namespace activemap::slam
