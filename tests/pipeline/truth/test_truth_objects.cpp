// The truth-objects file: a good file read to the solids it describes (units, yaw in
// degrees or radians, a cylinder's [d, h] and [d, d, h]), and every kind of bad file refused
// with the file, line and object named.
#include <gtest/gtest.h>

#include <cmath>

#include "activemap/pipeline/truth_objects.hpp"

namespace activemap::pipeline {
namespace {

constexpr const char* kGood = R"(frame: groundtruth
objects:
  - name: keyboard
    class: keyboard
    shape: cuboid
    centre: [1.0, 0.5, 0.75]
    yaw_deg: 90
    size: [0.45, 0.16, 0.03]
  - class: cup
    shape: cylinder
    centre: [0.8, 0.4, 0.78]
    size: [0.07, 0.09]
  - name: can
    class: cup
    shape: cylinder
    centre: [0.7, 0.4, 0.78]
    size: [0.066, 0.066, 0.12]
  - class: book
    shape: cuboid
    centre: [0.6, 0.3, 0.73]
    yaw_rad: 0.5
    size: [0.2, 0.3, 0.04]
)";

TEST(TruthObjects, ReadsCuboidsAndCylindersInMetresWithYawInDegreesOrRadians) {
  auto t = parse_truth_objects(kGood, "truth.yaml");
  ASSERT_TRUE(t) << t.why();
  ASSERT_EQ(t->solids.size(), 4u);
  const auto& kb = t->solids[0];
  EXPECT_EQ(kb.name, "keyboard");
  EXPECT_EQ(kb.class_name, "keyboard");
  EXPECT_EQ(kb.shape, slam::ObjectShape::cuboid);
  EXPECT_NEAR((kb.centre - Eigen::Vector3d(1.0, 0.5, 0.75)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(kb.yaw(), M_PI / 2, 1e-12);
  EXPECT_NEAR((kb.half_extents - Eigen::Vector3d(0.225, 0.08, 0.015)).norm(), 0.0, 1e-12);
  const auto& cup = t->solids[1];
  EXPECT_EQ(cup.name, "cup_1");  // no name: class and index
  EXPECT_TRUE(cup.is_cylinder());
  EXPECT_NEAR(cup.radius(), 0.035, 1e-12);
  EXPECT_NEAR(cup.half_extents.z(), 0.045, 1e-12);
  EXPECT_NEAR(t->solids[2].radius(), 0.033, 1e-12);  // [d, d, h]
  EXPECT_NEAR(t->solids[2].half_extents.z(), 0.06, 1e-12);
  EXPECT_NEAR(t->solids[3].yaw(), 0.5, 1e-12);
  for (const auto& s : t->solids) EXPECT_TRUE(s.valid()) << s.name;
}

// The message of a bad file, with `from` replaced by `to` in kGood.
std::string error_of(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  auto t = parse_truth_objects(text, "truth.yaml");
  EXPECT_FALSE(t) << "accepted: " << to;
  if (t) return {};
  EXPECT_EQ(t.status().kind(), ErrorKind::kBadInput);
  return t.why();
}

TEST(TruthObjects, RefusesABadFileNamingTheFileLineObjectAndField) {
  // A missing field.
  std::string e = error_of("    class: keyboard\n", "");
  EXPECT_NE(e.find("truth.yaml:3: objects[0] (keyboard): missing field 'class'"), std::string::npos)
      << e;
  e = error_of("    yaw_deg: 90\n", "");
  EXPECT_NE(e.find("objects[0] (keyboard): missing field 'yaw_deg'"), std::string::npos) << e;
  e = error_of("    centre: [0.8, 0.4, 0.78]\n", "");
  EXPECT_NE(e.find("objects[1] (cup): missing field 'centre'"), std::string::npos) << e;
  // An unknown shape.
  e = error_of("shape: cuboid\n    centre: [1.0", "shape: sphere\n    centre: [1.0");
  EXPECT_NE(e.find("truth.yaml:5: objects[0] (keyboard): shape: unknown shape 'sphere' (cuboid or "
                   "cylinder)"),
            std::string::npos)
      << e;
  // A size that is not positive, or the wrong length.
  e = error_of("[0.45, 0.16, 0.03]", "[0.45, -0.16, 0.03]");
  EXPECT_NE(e.find("objects[0] (keyboard): size[1]: -0.16"), std::string::npos) << e;
  EXPECT_NE(e.find("must be positive"), std::string::npos) << e;
  e = error_of("[0.07, 0.09]", "[0.07, 0]");
  EXPECT_NE(e.find("objects[1] (cup): size[1]"), std::string::npos) << e;
  e = error_of("[0.45, 0.16, 0.03]", "[0.45, 0.16]");
  EXPECT_NE(e.find("size: expected a list of 3 numbers"), std::string::npos) << e;
  e = error_of("[0.066, 0.066, 0.12]", "[0.066, 0.05, 0.12]");
  EXPECT_NE(e.find("objects[2] (can): size: a cylinder's is [d, h] or [d, d, h]"),
            std::string::npos)
      << e;
  // Not a finite number.
  e = error_of("[1.0, 0.5, 0.75]", "[1.0, .nan, 0.75]");
  EXPECT_NE(e.find("objects[0] (keyboard): centre[1]: not a finite number"), std::string::npos)
      << e;
  e = error_of("yaw_deg: 90", "yaw_deg: .inf");
  EXPECT_NE(e.find("yaw_deg: not a finite number"), std::string::npos) << e;
  e = error_of("[1.0, 0.5, 0.75]", "[1.0, half, 0.75]");
  EXPECT_NE(e.find("centre[1]: 'half' is not a number"), std::string::npos) << e;
  // Unknown keys, both yaws, a cylinder's yaw, a duplicate name.
  e = error_of("    yaw_deg: 90\n", "    yaw_deg: 90\n    colour: red\n");
  EXPECT_NE(e.find("objects[0] (keyboard): unknown key 'colour'"), std::string::npos) << e;
  e = error_of("    yaw_rad: 0.5\n", "    yaw_rad: 0.5\n    yaw_deg: 30\n");
  EXPECT_NE(e.find("objects[3] (book): give yaw_deg or yaw_rad, not both"), std::string::npos) << e;
  e = error_of("    size: [0.07, 0.09]\n", "    size: [0.07, 0.09]\n    yaw_deg: 3\n");
  EXPECT_NE(e.find("objects[1] (cup): a cylinder has no yaw"), std::string::npos) << e;
  e = error_of("name: can", "name: keyboard");
  EXPECT_NE(e.find("objects[2]: duplicate name 'keyboard'"), std::string::npos) << e;
  e = error_of("frame: groundtruth", "frames: groundtruth");
  EXPECT_NE(e.find("truth.yaml:1: unknown key 'frames'"), std::string::npos) << e;
}

TEST(TruthObjects, RefusesWhatIsNotATruthFile) {
  for (const char* text :
       {"", "objects: 3", "- a\n- b", "objects: [1, 2]", "objects: [{class: cup"}) {
    auto t = parse_truth_objects(text, "t.yaml");
    EXPECT_FALSE(t) << text;
    if (!t) {
      EXPECT_EQ(t.why().rfind("t.yaml", 0), 0u) << t.why();
    }
  }
  auto missing = read_truth_objects("/nonexistent/truth.yaml");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.why().find("/nonexistent/truth.yaml: not a readable file"), std::string::npos);
}

}  // namespace
}  // namespace activemap::pipeline
