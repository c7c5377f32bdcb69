#pragma once
// Loads a Wavefront OBJ (tinyobjloader) into a render::MeshData: triangulated, per-vertex
// normals (computed when the file has none), texture coordinates when present, and the
// materials' diffuse colours as vertex colours.
#include <Eigen/Geometry>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "activemap/render/mesh_data.hpp"

namespace activemap::hw::sim {

struct ObjMesh {
  render::MeshData mesh;
  std::filesystem::path diffuse_texture;  // the first material's map_Kd, resolved; may be empty
};

class ObjLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws ObjLoadError naming the file when it cannot be read or has no triangles.
ObjMesh load_obj_mesh(const std::filesystem::path& file);

// Applies p' = A p to the positions (and the inverse transpose to the normals).
void transform_mesh(render::MeshData* mesh, const Eigen::Affine3d& A);

}  // namespace activemap::hw::sim
