#pragma once
// Triangle meshes from STL files (binary or ASCII), for the arm's collision bodies.
#include <Eigen/Core>
#include <filesystem>
#include <vector>

namespace activemap::hw::arm {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // m, in the mesh frame (after scale)
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices
};

// Reads an STL (binary or ASCII), scales it, merges duplicate vertices. Throws ArmError
// on a missing, truncated or empty file.
TriangleMesh load_stl(const std::filesystem::path& file,
                      const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// Vertex clustering: snaps vertices to a grid of `cell_m`, merges each cell's vertices into
// their mean and drops the triangles that collapse. Keeps the shape within about a cell.
TriangleMesh simplify_by_clustering(const TriangleMesh& mesh, double cell_m);

}  // namespace activemap::hw::arm
