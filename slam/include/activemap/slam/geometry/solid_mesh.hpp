#pragma once
// Triangle meshes of the map's primitive solids, in the solid's own frame (centred, z up,
// metres): a box with per-face texture coordinates, an upright capped cylinder. Shared by
// the renderer (render::make_cuboid / make_cylinder) and the glTF export of the map.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace activemap::slam {

struct SolidMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // unit, outward
  std::vector<Eigen::Vector2f> uvs;
  std::vector<uint32_t> indices;         // counter-clockwise seen from outside
};

// Texture coordinates run over a face's size divided by `texture_tile_m` (one repeat per
// texture_tile_m metres; <= 0: once per face).
SolidMesh box_mesh(const Eigen::Vector3d& half_extents, double texture_tile_m = 0.0);
SolidMesh cylinder_mesh(double radius, double half_height, int segments, double texture_tile_m = 0.0);

}  // namespace activemap::slam
