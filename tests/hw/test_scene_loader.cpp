// Scene files: valid ones load; each kind of bad input gives its own file:line message.
#include <gtest/gtest.h>

#include <numbers>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/render/mesh_data.hpp"
#include "common/temp_dir.hpp"

using namespace activemap::hw::sim;
using activemap::testing::TempDir;

namespace {
// A small valid scene; tests replace parts of it.
const char* kValid = R"(desk:
  size: [0.6, 0.8]
  centre: [0.4, 0.0]
  texture: textures/cc0/wood_013_color_512.jpg
objects:
  - name: cup
    class: cup
    shape: cylinder
    position: [0.3, 0.1]
    size: [0.08, 0.08, 0.1]
  - name: box
    class: box
    shape: cuboid
    position: [0.5, -0.1]
    yaw: 30
    size: [0.1, 0.05, 0.2]
    texture: textures/cc0/cardboard_box_512.jpg
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// Loads text, expects failure and one error containing `needle` on `line`.
void expect_error(const std::string& text, const std::string& needle, int line) {
  TempDir dir;
  const auto file = dir.write("scene.yaml", text);
  const SceneLoadResult r = load_scene(file);
  EXPECT_FALSE(r.scene.has_value());
  bool found = false;
  std::string all;
  for (const auto& e : r.errors) {
    all += e.str() + "\n";
    if (e.message.find(needle) != std::string::npos) {
      found = true;
      EXPECT_EQ(e.line, line) << e.str();
      EXPECT_EQ(e.file, file);
      EXPECT_NE(e.str().find(file.string() + ":" + std::to_string(line) + ": "), std::string::npos);
    }
  }
  EXPECT_TRUE(found) << "no error mentioning '" << needle << "' in:\n" << all;
}
}  // namespace

TEST(SceneLoader, ValidSceneLoadsWithItsValuesAndDefaults) {
  TempDir dir;
  const SceneLoadResult r = load_scene(dir.write("scene.yaml", kValid));
  ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : r.errors[0].str());
  const Scene& s = *r.scene;
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].shape, Shape::kCylinder);
  EXPECT_EQ(s.objects[1].class_name, "box");
  EXPECT_NEAR(s.objects[1].yaw, 30.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(s.objects[1].texture));
  EXPECT_TRUE(std::filesystem::exists(s.desk.texture));
  EXPECT_EQ(s.camera.intrinsics.width, 640);  // default
  const auto T = s.T_world_object(1);
  EXPECT_NEAR(T.translation().z(), 0.1, 1e-12);  // stands on the desk: centre at h / 2
}

TEST(SceneLoader, ShippedScenesAreValid) {
  std::vector<std::filesystem::path> files = {activemap::testing::source_dir() / "assets/scenes/default.yaml"};
  for (int i = 1; i <= 7; ++i)
    files.push_back(activemap::testing::source_dir() / ("assets/scenes/paper/scene" + std::to_string(i) + ".yaml"));
  const size_t expected_objects[] = {6, 4, 6, 8, 11};
  for (size_t k = 0; k < files.size(); ++k) {
    const SceneLoadResult r = load_scene(files[k]);
    std::string all;
    for (const auto& e : r.errors) all += e.str() + "\n";
    ASSERT_TRUE(r.scene) << all;
    if (k < 5) {
      EXPECT_EQ(r.scene->objects.size(), expected_objects[k]) << files[k];
    }
    for (const auto& o : r.scene->objects) {
      EXPECT_GE(o.size.maxCoeff(), 0.02) << o.name;
      EXPECT_LE(o.size.maxCoeff(), 0.2501) << o.name;
    }
  }
}

TEST(SceneLoader, UnknownKey) {
  expect_error(replace(kValid, "    yaw: 30\n", "    yaw: 30\n    colour_name: red\n"), "unknown key 'colour_name'", 16);
}

TEST(SceneLoader, UnknownTopLevelSection) {
  expect_error(std::string(kValid) + "lighting: {}\n", "unknown key 'lighting'", 18);
}

TEST(SceneLoader, WrongTypeOfValue) {
  expect_error(replace(kValid, "yaw: 30", "yaw: thirty"), "expected a finite number, got 'thirty'", 15);
}

TEST(SceneLoader, WrongLengthOfList) {
  expect_error(replace(kValid, "position: [0.3, 0.1]", "position: [0.3, 0.1, 0.0]"), "expected a list of 2 numbers", 9);
}

TEST(SceneLoader, MissingRequiredKey) {
  expect_error(replace(kValid, "    class: cup\n", ""), "missing required key 'class'", 6);
}

TEST(SceneLoader, OverlappingObjects) {
  expect_error(replace(kValid, "position: [0.5, -0.1]", "position: [0.33, 0.12]"), "overlaps object 'cup'", 11);
}

TEST(SceneLoader, ObjectOffTheDesk) {
  expect_error(replace(kValid, "position: [0.3, 0.1]", "position: [0.3, 0.38]"), "object 'cup' is off the desk", 6);
}

TEST(SceneLoader, MissingTexture) {
  expect_error(replace(kValid, "textures/cc0/cardboard_box_512.jpg", "textures/no_such.jpg"),
               "texture 'textures/no_such.jpg' not found", 17);
}

TEST(SceneLoader, MissingMesh) {
  expect_error(replace(kValid, "    shape: cuboid\n", "    mesh: models/none.obj\n"), "mesh 'models/none.obj' not found", 13);
}

TEST(SceneLoader, BadShapeName) {
  expect_error(replace(kValid, "shape: cuboid", "shape: sphere"), "'sphere' is not cuboid or cylinder", 13);
}

TEST(SceneLoader, CylinderNeedsEqualDiameters) {
  expect_error(replace(kValid, "size: [0.08, 0.08, 0.1]", "size: [0.08, 0.05, 0.1]"), "a cylinder needs [d, d, h]", 10);
}

TEST(SceneLoader, NonPositiveSize) {
  expect_error(replace(kValid, "size: [0.1, 0.05, 0.2]", "size: [0.1, 0.0, 0.2]"), "all extents must be > 0", 16);
}

TEST(SceneLoader, DuplicateNames) {
  expect_error(replace(kValid, "name: box", "name: cup"), "duplicate object name 'cup'", 11);
}

TEST(SceneLoader, YamlSyntaxError) {
  expect_error(replace(kValid, "size: [0.6, 0.8]", "size: [0.6, 0.8"), "YAML syntax error", 3);
}

TEST(SceneLoader, MissingFileIsAnErrorNotACrash) {
  const SceneLoadResult r = load_scene("/no/such/scene.yaml");
  ASSERT_FALSE(r.scene);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].message.find("not found"), std::string::npos);
  EXPECT_THROW(load_scene_or_throw("/no/such/scene.yaml"), SceneLoadFailure);
}

TEST(SceneLoader, ReportsEveryProblemAtOnce) {
  TempDir dir;
  std::string text = replace(kValid, "yaw: 30", "yaw: thirty");
  text = replace(text, "    class: cup\n", "    class: cup\n    wobble: 1\n");
  const SceneLoadResult r = load_scene(dir.write("scene.yaml", text));
  EXPECT_GE(r.errors.size(), 2u);
}

TEST(SceneLoader, MeshObjectGetsTheMeshOrientedBoundingBox) {
  TempDir dir;
  const std::string text = replace(kValid, "    shape: cuboid\n    position: [0.5, -0.1]\n    yaw: 30\n    size: [0.1, 0.05, 0.2]\n",
                                   "    mesh: models/household/cc0/tetrapak/tetrapak.obj\n    scale: 0.01\n    up: y\n"
                                   "    position: [0.5, -0.1]\n    yaw: 30\n");
  const SceneLoadResult r = load_scene(dir.write("scene.yaml", text));
  ASSERT_TRUE(r.scene) << (r.errors.empty() ? "" : r.errors[0].str());
  const SceneObject& o = r.scene->objects[1];
  ASSERT_TRUE(o.is_mesh());
  // The catalogue gives the milk carton as w 9.55, d 9.5, h 26.5 cm.
  EXPECT_NEAR(o.size.z(), 0.265, 0.002);
  EXPECT_NEAR(std::max(o.size.x(), o.size.y()), 0.0955, 0.002);
  EXPECT_NEAR(std::min(o.size.x(), o.size.y()), 0.095, 0.002);
  // Every mesh vertex lies inside the ground-truth box.
  const Eigen::Vector3d h = o.half_extents();
  for (const auto& p : o.mesh_data->positions) {
    const Eigen::Vector3d q = o.T_object_mesh * p.cast<double>();
    EXPECT_LE(std::abs(q.x()), h.x() + 1e-5);
    EXPECT_LE(std::abs(q.y()), h.y() + 1e-5);
    EXPECT_LE(std::abs(q.z()), h.z() + 1e-5);
  }
}
