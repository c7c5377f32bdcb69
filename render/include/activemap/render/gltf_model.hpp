#pragma once
// glTF 2.0 models (.gltf with external or embedded buffers, and .glb) read with tinygltf:
// every triangle primitive of every mesh reachable from the default scene, with the node
// transforms applied, the PBR base colour factor and base-colour texture (with
// KHR_texture_transform baked into the texture coordinates). Model coordinates are the
// file's (glTF: metres, +y up).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "activemap/render/mesh_data.hpp"

namespace activemap::render {

struct GltfPrimitive {
  MeshData mesh;                              // model frame (node transforms applied)
  Eigen::Vector4f base_colour{1, 1, 1, 1};    // baseColorFactor, linear RGBA
  int texture = -1;                           // index into GltfModel::textures, -1 = none
  std::string name;                           // "mesh name/primitive index", for messages
};

struct GltfModel {
  std::filesystem::path file;
  std::vector<GltfPrimitive> primitives;
  std::vector<cv::Mat> textures;  // CV_8UC3 BGR, one per glTF image that a material uses
  Eigen::AlignedBox3f bounds;     // of all vertex positions, model frame

  size_t triangle_count() const;
  std::vector<Eigen::Vector3f> positions() const;  // every vertex of every primitive
};

// Extensions the loader understands; a file that *requires* any other one is refused.
const std::vector<std::string>& supported_gltf_extensions();

// Throws RenderError naming the file and the problem: unreadable or malformed file, a
// missing buffer or image, an accessor or index out of range, a required extension that
// is not supported, no triangles at all.
// The file must be a regular file of at most 512 MiB, and so must every buffer and image it
// names; a model is limited to 20 million vertices and 100,000 primitives (node instances
// counted each time) and 256 levels of nodes (docs/formats.md "Limits").
GltfModel load_gltf(const std::filesystem::path& file);
// The same on the file's bytes: `binary` for .glb; `file` names it in errors; external
// buffers and images are looked up in base_dir.
GltfModel load_gltf_from_memory(const std::string& bytes, const std::string& file, bool binary,
                                const std::filesystem::path& base_dir);

}  // namespace activemap::render
