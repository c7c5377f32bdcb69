#include "activemap/render/mesh_data.hpp"

#include "activemap/slam/geometry/solid_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace activemap::render {

bool MeshData::valid() const {
  const size_t n = positions.size();
  if (n == 0 || indices.empty() || indices.size() % 3 != 0) return false;
  if (normals.size() != n) return false;
  if (!uvs.empty() && uvs.size() != n) return false;
  if (!colours.empty() && colours.size() != n) return false;
  for (uint32_t i : indices)
    if (i >= n) return false;
  return true;
}

namespace {
MeshData from_solid(slam::SolidMesh&& s) {
  MeshData m;
  m.positions = std::move(s.positions);
  m.normals = std::move(s.normals);
  m.uvs = std::move(s.uvs);
  m.indices = std::move(s.indices);
  return m;
}
}  // namespace

MeshData make_cuboid(const Eigen::Vector3d& half_extents, double texture_tile_m) {
  return from_solid(slam::box_mesh(half_extents, texture_tile_m));
}

MeshData make_cylinder(double radius, double half_height, int segments, double texture_tile_m) {
  return from_solid(slam::cylinder_mesh(radius, half_height, segments, texture_tile_m));
}

}  // namespace activemap::render
