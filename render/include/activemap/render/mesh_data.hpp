#pragma once
// Triangle meshes on the CPU side, in model coordinates (metres), and the primitive
// solids of the simulated desk.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace activemap::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;  // m
  std::vector<Eigen::Vector3f> normals;    // unit
  std::vector<Eigen::Vector2f> uvs;        // texture coordinates (repeat), may be empty
  std::vector<Eigen::Vector3f> colours;    // per-vertex linear RGB, may be empty (= white)
  std::vector<uint32_t> indices;           // triangles, counter-clockwise seen from outside

  size_t triangle_count() const { return indices.size() / 3; }
  bool valid() const;  // sizes agree, indices in range, at least one triangle
};

// Axis-aligned box centred at the origin with the given half extents (m). Each face's
// texture coordinates run over the face's size divided by `texture_tile_m` (one repeat
// per texture_tile_m metres; <= 0: the texture is stretched once over each face).
MeshData make_cuboid(const Eigen::Vector3d& half_extents, double texture_tile_m);

// Upright cylinder (axis z) centred at the origin, with top and bottom caps.
MeshData make_cylinder(double radius, double half_height, int segments, double texture_tile_m);

}  // namespace activemap::render
