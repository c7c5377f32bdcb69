// glTF / GLB files that claim more than they hold: a clear RenderError naming the file and
// the accessor, never std::bad_alloc, never a read of /dev/zero.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "activemap/render/gltf_model.hpp"
#include "activemap/render/render_error.hpp"
#include "common/temp_dir.hpp"

namespace activemap::render {
namespace {

// One triangle; `count` is what the POSITION accessor claims.
std::string triangle_json(const std::string& count, const std::string& buffer_uri = "") {
  return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"byteLength": 36)" +
         (buffer_uri.empty() ? std::string() : ", \"uri\": \"" + buffer_uri + "\"") + R"(}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": )" +
         count + R"(, "type": "VEC3"}]})";
}

std::string glb(std::string json, const std::string& bin) {
  while (json.size() % 4) json += ' ';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const uint32_t total = 12 + 8 + static_cast<uint32_t>(json.size()) + 8 + static_cast<uint32_t>(bin.size());
  return "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(json.size())) + "JSON" + json +
         u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

std::string load_error(const std::filesystem::path& file) {
  try {
    load_gltf(file);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(GltfLimits, AnAccessorClaimingABillionElementsIsAClearError) {
  testing::TempDir dir;
  const std::string bin(36, '\0');
  ASSERT_EQ(load_error(dir.write("ok.glb", glb(triangle_json("3"), bin))), "");
  const auto bad = dir.write("claims.glb", glb(triangle_json("1000000000"), bin));
  EXPECT_LT(std::filesystem::file_size(bad), 600u);  // a few hundred bytes
  const std::string e = load_error(bad);
  EXPECT_NE(e.find("claims.glb: mesh '' primitive 0 POSITION: accessor 0 claims 1000000000 elements"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("holds 36 bytes"), std::string::npos) << e;
}

TEST(GltfLimits, ABufferNamingADeviceIsRefused) {
  testing::TempDir dir;
  const std::string e = load_error(dir.write("zero.gltf", triangle_json("3", "/dev/zero")));
  EXPECT_NE(e.find("zero.gltf: "), std::string::npos) << e;
  EXPECT_NE(e.find("/dev/zero"), std::string::npos) << e;
}

TEST(GltfLimits, SharedChildrenCannotMultiplyWithoutBound) {
  // 40 levels, each node naming the next twice: 2^40 instances of one triangle.
  std::string nodes = "[";
  for (int i = 0; i < 40; ++i) nodes += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]},";
  nodes += "{\"mesh\": 0}]";
  std::string json = triangle_json("3");
  const std::string from = R"("nodes": [{"mesh": 0}])";
  json.replace(json.find(from), from.size(), "\"nodes\": " + nodes);
  testing::TempDir dir;
  const std::string e = load_error(dir.write("bomb.glb", glb(json, std::string(36, '\0'))));
  EXPECT_NE(e.find("bomb.glb: more than 100000"), std::string::npos) << e;
}

TEST(GltfLimits, AZeroFilledAccessorOverTheVertexLimitIsRefused) {
  std::string json = triangle_json("4000000000");
  const std::string from = R"({"bufferView": 0, "componentType")";
  json.replace(json.find(from), from.size(), R"({"componentType")");  // no buffer view: zeros
  testing::TempDir dir;
  const std::string e = load_error(dir.write("zeros.glb", glb(json, std::string(36, '\0'))));
  EXPECT_NE(e.find("accessor 0 claims 4000000000 elements, more than the limit"), std::string::npos) << e;
}

TEST(GltfLimits, AnImageViewPastItsBufferIsRefused) {
  // The fuzzer's finding: tinygltf hands the image decoder a span past the buffer's end.
  const std::string e = load_error("tests/fuzz/corpus/gltf/image_view_past_buffer.glb");
  EXPECT_NE(e.find("reaches past the end of its"), std::string::npos) << e;
  const std::string dicom = load_error("tests/fuzz/corpus/gltf/image_not_png_dicom.glb");
  EXPECT_NE(dicom.find("not a PNG or JPEG image"), std::string::npos) << dicom;
  EXPECT_EQ(load_error("tests/fuzz/corpus/gltf/BoxTextured.glb"), "");
}

}  // namespace
}  // namespace activemap::render
