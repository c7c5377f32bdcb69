// map.json round trip and errors; map.glb checked by an independent glTF loader (tinygltf).
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <numbers>

#include "activemap/slam/map/map_glb.hpp"
#include "activemap/slam/map/map_json.hpp"
#include "common/temp_dir.hpp"

using namespace activemap::slam;

namespace {
ObjectMap sample_map() {
  ObjectMap m;
  m.table.normal = Eigen::Vector3d(0.01, 0.0, 1.0).normalized();
  m.table.d = -0.002;
  MapObject box;
  box.id = 3;
  box.class_name = "box";
  box.shape = ObjectShape::cuboid;
  box.centre = {0.45, -0.1, 0.11};
  box.rpy = {0.0, 0.0, 0.4};
  box.half_extents = {0.08, 0.035, 0.11};
  box.observations = 12;
  box.entropy = 30.5;
  box.completeness = 0.4;
  MapObject cup;
  cup.id = 7;
  cup.class_name = "cup";
  cup.shape = ObjectShape::cylinder;
  cup.centre = {0.33, 0.12, 0.05};
  cup.half_extents = {0.04, 0.04, 0.05};
  Eigen::Matrix<double, 9, 9> cov = Eigen::Matrix<double, 9, 9>::Identity() * 1e-4;
  cov(0, 1) = cov(1, 0) = 2e-5;
  cup.covariance = cov;
  m.objects = {box, cup};
  return m;
}
}  // namespace

TEST(ObjectMapJson, RoundTrip) {
  activemap::testing::TempDir dir;
  const ObjectMap m = sample_map();
  write_object_map(dir.path() / "map.json", m);
  const ObjectMap back = read_object_map(dir.path() / "map.json");
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_NEAR((back.table.normal - m.table.normal).norm(), 0.0, 1e-12);
  EXPECT_EQ(back.objects[0].id, 3);
  EXPECT_EQ(back.objects[1].shape, ObjectShape::cylinder);
  EXPECT_NEAR((back.objects[0].centre - m.objects[0].centre).norm(), 0.0, 1e-12);
  EXPECT_NEAR(back.objects[0].rpy.z(), 0.4, 1e-12);
  ASSERT_TRUE(back.objects[1].covariance);
  EXPECT_DOUBLE_EQ((*back.objects[1].covariance)(0, 1), 2e-5);
  EXPECT_NEAR(back.objects[1].volume(), std::numbers::pi * 0.04 * 0.04 * 0.1, 1e-12);
}

TEST(ObjectMapJson, BadFilesNameTheProblem) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      object_map_from_json(text, "m.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const MapFormatError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("{", "not JSON");
  expect_error("{\"objects\": 3}", "missing 'objects'");
  expect_error(R"({"objects": [{"id": 1, "class": "cup", "shape": "sphere"}]})", "objects[0]: 'shape'");
  expect_error(R"({"objects": [{"id": 1, "class": "cup", "shape": "cuboid", "centre": [0, 0], "rpy": [0, 0, 0],
                 "half_extents": [1, 1, 1]}]})", "'centre' must be a list of 3");
  expect_error(R"({"objects": [{"id": 1, "class": "cup", "shape": "cuboid", "centre": [0, 0, 0], "rpy": [0, 0, 0],
                 "half_extents": [1, 0, 1]}]})", "half_extents must be > 0");
  EXPECT_THROW(read_object_map("/no/such/map.json"), MapFormatError);
}

TEST(ObjectMapGlb, AnIndependentGltfLoaderReadsTheBoxesAndCylinders) {
  activemap::testing::TempDir dir;
  ObjectMap m = sample_map();
  MapObject broken = m.objects[0];
  broken.id = 9;
  broken.half_extents.x() = std::nan("");
  m.objects.push_back(broken);  // skipped, never written
  const auto file = dir.path() / "map.glb";
  write_object_map_glb(file, m);
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, file.string())) << err;
  EXPECT_TRUE(err.empty()) << err;
  ASSERT_EQ(model.meshes.size(), 2u);
  ASSERT_EQ(model.materials.size(), 2u);
  // The box's POSITION accessor spans exactly its half extents.
  const auto& prim = model.meshes[0].primitives[0];
  const auto& pos = model.accessors[static_cast<size_t>(prim.attributes.at("POSITION"))];
  ASSERT_EQ(pos.maxValues.size(), 3u);
  EXPECT_NEAR(pos.maxValues[0], 0.08, 1e-6);
  EXPECT_NEAR(pos.minValues[2], -0.11, 1e-6);
  EXPECT_EQ(model.accessors[static_cast<size_t>(prim.indices)].count, 36u);
  // The node matrix places the box at its centre (column-major translation).
  const auto& node = model.nodes[0];
  ASSERT_EQ(node.matrix.size(), 16u);
  EXPECT_NEAR(node.matrix[12], 0.45, 1e-12);
  EXPECT_NEAR(node.matrix[14], 0.11, 1e-12);
  // Index data is in range of the vertex data.
  const auto& iacc = model.accessors[static_cast<size_t>(prim.indices)];
  const auto& iview = model.bufferViews[static_cast<size_t>(iacc.bufferView)];
  const auto* idx = reinterpret_cast<const uint32_t*>(model.buffers[0].data.data() + iview.byteOffset);
  for (size_t k = 0; k < iacc.count; ++k) EXPECT_LT(idx[k], pos.count);
}
