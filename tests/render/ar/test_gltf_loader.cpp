// glTF loading: every shipped model, hand-made files with a known answer (node transforms,
// KHR_texture_transform, several primitives), and files with a missing buffer, a bad
// index or an unsupported required extension.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "activemap/render/gltf_model.hpp"
#include "activemap/render/render_error.hpp"
#include "common/temp_dir.hpp"

namespace ar = activemap::render;
using activemap::testing::TempDir;

namespace {

// One triangle in a .bin: positions (0,0,0) (1,0,0) (0,1,0), uvs (0,0) (1,0) (0,1),
// indices 0 1 2 (uint16, padded): 36 + 24 + 8 = 68 bytes.
std::vector<char> triangle_bin(uint16_t last_index = 2) {
  const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const float uv[6] = {0, 0, 1, 0, 0, 1};
  const uint16_t idx[4] = {0, 1, last_index, 0};
  std::vector<char> b(68);
  std::memcpy(b.data(), pos, 36);
  std::memcpy(b.data() + 36, uv, 24);
  std::memcpy(b.data() + 60, idx, 8);
  return b;
}

// A .gltf with one mesh of `primitives` copies of the triangle (each with its own base
// colour), under a parent node (translation 1 2 3) with a child node (scale 2).
std::string triangle_gltf(const std::string& extra_top = "", const std::string& texture_ext = "",
                          int primitives = 1, const std::string& uri = "tri.bin") {
  std::string prims;
  for (int i = 0; i < primitives; ++i) {
    if (i) prims += ",";
    prims += R"({"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": )" +
             std::to_string(i) + "}";
  }
  std::string mats;
  for (int i = 0; i < primitives; ++i) {
    if (i) mats += ",";
    mats += R"({"pbrMetallicRoughness": {"baseColorFactor": [)" + std::to_string(0.25 * (i + 1)) +
            R"(, 0.5, 0.75, 1.0])" + (i == 0 ? R"(, "baseColorTexture": {"index": 0)" + texture_ext + "}" : "") + "}}";
  }
  return R"({"asset": {"version": "2.0"},)" + extra_top + R"(
 "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"translation": [1, 2, 3], "children": [1]}, {"scale": [2, 2, 2], "mesh": 0}],
 "meshes": [{"name": "tri", "primitives": [)" + prims + R"(]}],
 "materials": [)" + mats + R"(],
 "textures": [{"source": 0}],
 "images": [{"uri": "tex.png"}],
 "buffers": [{"uri": ")" + uri + R"(", "byteLength": 68}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                 {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                 {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
               {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]
})";
}

// A 2x2 PNG texture: red, green / blue, white.
void write_texture(const std::filesystem::path& dir) {
  cv::Mat img(2, 2, CV_8UC3);
  img.at<cv::Vec3b>(0, 0) = {0, 0, 255};
  img.at<cv::Vec3b>(0, 1) = {0, 255, 0};
  img.at<cv::Vec3b>(1, 0) = {255, 0, 0};
  img.at<cv::Vec3b>(1, 1) = {255, 255, 255};
  cv::imwrite((dir / "tex.png").string(), img);
}

std::filesystem::path write_case(const TempDir& tmp, const std::string& gltf, bool with_bin = true,
                                 uint16_t last_index = 2) {
  if (with_bin) {
    const auto b = triangle_bin(last_index);
    std::ofstream(tmp.path() / "tri.bin", std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  write_texture(tmp.path());
  return tmp.write("model.gltf", gltf);
}

std::string load_error(const std::filesystem::path& f) {
  try {
    ar::load_gltf(f);
  } catch (const ar::RenderError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GltfLoader, LoadsEveryShippedModel) {
  const auto root = activemap::testing::source_dir() / "assets/models";
  int count = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = e.path().extension();
    if (ext != ".glb" && ext != ".gltf") continue;
    SCOPED_TRACE(e.path().string());
    const ar::GltfModel m = ar::load_gltf(e.path());
    EXPECT_GT(m.primitives.size(), 0u);
    EXPECT_GT(m.triangle_count(), 0u);
    EXPECT_FALSE(m.bounds.isEmpty());
    EXPECT_TRUE(m.bounds.sizes().allFinite());
    for (const auto& p : m.primitives) {
      EXPECT_TRUE(p.mesh.valid()) << p.name;
      EXPECT_LT(p.texture, static_cast<int>(m.textures.size()));
    }
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(GltfLoader, ShippedModelsHaveTheirKnownContents) {
  const auto root = activemap::testing::source_dir() / "assets/models/glb";
  const ar::GltfModel engine = ar::load_gltf(root / "khronos/2CylinderEngine.glb");
  // 29 meshes with 75,730 triangles; several nodes reuse a mesh, so the scene draws
  // 121,496 (both counted from the file's JSON with Python's json module, apart from tinygltf).
  EXPECT_EQ(engine.triangle_count(), 121496u);
  const ar::GltfModel box = ar::load_gltf(root / "khronos/BoxTextured.glb");
  EXPECT_EQ(box.triangle_count(), 12u);
  ASSERT_EQ(box.textures.size(), 1u);
  EXPECT_EQ(box.primitives[0].texture, 0);
  EXPECT_NEAR(box.bounds.sizes().x(), 1.0f, 1e-4f);  // the unit cube
  const ar::GltfModel truck = ar::load_gltf(root / "kenney/vehicle-truck-red.glb");
  EXPECT_GE(truck.primitives.size(), 6u);
  EXPECT_EQ(truck.textures.size(), 1u);  // the shared Textures/colormap.png
}

TEST(GltfLoader, AppliesNodeTransformsAndMaterial) {
  TempDir tmp;
  const ar::GltfModel m = ar::load_gltf(write_case(tmp, triangle_gltf()));
  ASSERT_EQ(m.primitives.size(), 1u);
  const auto& mesh = m.primitives[0].mesh;
  ASSERT_EQ(mesh.positions.size(), 3u);
  // parent translation (1 2 3) after child scale 2
  EXPECT_TRUE(mesh.positions[0].isApprox(Eigen::Vector3f(1, 2, 3)));
  EXPECT_TRUE(mesh.positions[1].isApprox(Eigen::Vector3f(3, 2, 3)));
  EXPECT_TRUE(mesh.positions[2].isApprox(Eigen::Vector3f(1, 4, 3)));
  EXPECT_TRUE(mesh.normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));  // computed, none in file
  EXPECT_TRUE(m.primitives[0].base_colour.isApprox(Eigen::Vector4f(0.25f, 0.5f, 0.75f, 1.0f)));
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // BGR of red
  EXPECT_TRUE(mesh.uvs[1].isApprox(Eigen::Vector2f(1, 0)));
}

TEST(GltfLoader, BakesKhrTextureTransform) {
  TempDir tmp;
  const std::string ext =
      R"(, "extensions": {"KHR_texture_transform": {"offset": [0.5, 0.25], "scale": [2, 3], "rotation": 1.5707963}})";
  const ar::GltfModel m =
      ar::load_gltf(write_case(tmp, triangle_gltf(R"( "extensionsUsed": ["KHR_texture_transform"],)", ext)));
  const auto& uv = m.primitives[0].mesh.uvs;
  // uv' = T R S uv with R = [cos sin; -sin cos]: (1,0) -> S (2,0) -> R (0,-2) -> T (0.5,-1.75)
  EXPECT_NEAR(uv[1].x(), 0.5f, 1e-5f);
  EXPECT_NEAR(uv[1].y(), -1.75f, 1e-5f);
  // (0,1) -> (0,3) -> (3,0) -> (3.5,0.25)
  EXPECT_NEAR(uv[2].x(), 3.5f, 1e-5f);
  EXPECT_NEAR(uv[2].y(), 0.25f, 1e-5f);
}

TEST(GltfLoader, KeepsSeveralPrimitivesPerMesh) {
  TempDir tmp;
  const ar::GltfModel m = ar::load_gltf(write_case(tmp, triangle_gltf("", "", 3)));
  ASSERT_EQ(m.primitives.size(), 3u);
  EXPECT_EQ(m.triangle_count(), 3u);
  EXPECT_EQ(m.primitives[0].texture, 0);
  EXPECT_EQ(m.primitives[1].texture, -1);
  EXPECT_NEAR(m.primitives[2].base_colour.x(), 0.75f, 1e-6f);
}

TEST(GltfLoader, MissingBufferIsAClearError) {
  TempDir tmp;
  const std::string e = load_error(write_case(tmp, triangle_gltf(), /*with_bin=*/false));
  EXPECT_NE(e.find("model.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("tri.bin"), std::string::npos) << e;
}

TEST(GltfLoader, BadIndexIsAClearError) {
  TempDir tmp;
  const std::string e = load_error(write_case(tmp, triangle_gltf(), true, /*last_index=*/7));
  EXPECT_NE(e.find("index 7"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST(GltfLoader, AccessorPastTheBufferIsAClearError) {
  TempDir tmp;
  std::string g = triangle_gltf();
  const std::string from = R"("count": 3, "type": "VEC3")", to = R"("count": 30, "type": "VEC3")";
  g.replace(g.find(from), from.size(), to);
  const std::string e = load_error(write_case(tmp, g));
  EXPECT_FALSE(e.empty());
  EXPECT_NE(e.find("model.gltf"), std::string::npos) << e;
}

TEST(GltfLoader, UnsupportedRequiredExtensionIsAClearError) {
  TempDir tmp;
  const std::string e = load_error(write_case(
      tmp, triangle_gltf(R"( "extensionsUsed": ["KHR_draco_mesh_compression"], "extensionsRequired": ["KHR_draco_mesh_compression"],)")));
  EXPECT_NE(e.find("KHR_draco_mesh_compression"), std::string::npos) << e;
  EXPECT_NE(e.find("not supported"), std::string::npos) << e;
}

TEST(GltfLoader, NotAFileOrNotGltf) {
  TempDir tmp;
  EXPECT_NE(load_error(tmp.path() / "nothing.glb").find("no such file"), std::string::npos);
  EXPECT_NE(load_error(tmp.write("x.obj", "v 0 0 0\n")).find("not a glTF file"), std::string::npos);
  EXPECT_FALSE(load_error(tmp.write("broken.glb", "glTF garbage")).empty());
}
