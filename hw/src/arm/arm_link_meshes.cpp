#include "activemap/hw/arm/arm_link_meshes.hpp"

#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "activemap/slam/geometry/solid_mesh.hpp"

namespace activemap::hw::arm {
namespace {

TriangleMesh from_solid(const slam::SolidMesh& s) {
  // The solids repeat vertices per face (for normals and uvs); a triangle mesh needs only
  // the positions, so equal positions are merged.
  TriangleMesh m;
  std::map<std::array<float, 3>, int> ids;
  std::vector<int> remap(s.positions.size());
  for (size_t i = 0; i < s.positions.size(); ++i) {
    const Eigen::Vector3f& p = s.positions[i];
    const auto [it, fresh] = ids.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, static_cast<int>(m.vertices.size()));
    if (fresh) m.vertices.push_back(p.cast<double>());
    remap[i] = it->second;
  }
  for (size_t k = 0; k + 2 < s.indices.size(); k += 3) {
    const Eigen::Vector3i t(remap[s.indices[k]], remap[s.indices[k + 1]], remap[s.indices[k + 2]]);
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) m.triangles.push_back(t);
  }
  return m;
}

// A UV sphere: `rings` latitude bands, `segments` longitudes, counter-clockwise outside.
TriangleMesh sphere_mesh(double radius, int rings = 12, int segments = 24) {
  TriangleMesh m;
  m.vertices.emplace_back(0.0, 0.0, radius);  // north pole, 0
  for (int r = 1; r < rings; ++r) {
    const double theta = std::numbers::pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * std::numbers::pi * s / segments;
      m.vertices.emplace_back(radius * std::sin(theta) * std::cos(phi), radius * std::sin(theta) * std::sin(phi),
                              radius * std::cos(theta));
    }
  }
  const int south = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, -radius);
  auto at = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(0, at(1, s), at(1, s + 1));
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(south, at(rings - 1, s + 1), at(rings - 1, s));
  return m;
}

TriangleMesh geometry_mesh(const CollisionGeometry& c, std::map<std::string, TriangleMesh>* stl_cache) {
  switch (c.kind) {
    case CollisionGeometry::Kind::kMesh: {
      const std::string key = c.mesh.string() + "|" + std::to_string(c.mesh_scale.x()) + "," +
                              std::to_string(c.mesh_scale.y()) + "," + std::to_string(c.mesh_scale.z());
      auto it = stl_cache->find(key);
      if (it == stl_cache->end()) it = stl_cache->emplace(key, load_stl(c.mesh, c.mesh_scale)).first;
      return it->second;
    }
    case CollisionGeometry::Kind::kBox:
      return from_solid(slam::box_mesh(0.5 * c.box_size));
    case CollisionGeometry::Kind::kCylinder:
      return from_solid(slam::cylinder_mesh(c.radius, 0.5 * c.length, 32));
    case CollisionGeometry::Kind::kSphere:
      return sphere_mesh(c.radius);
  }
  return {};
}

}  // namespace

std::vector<ArmLinkMesh> load_arm_link_meshes(const ArmModel& model, double simplify_cell_m) {
  std::map<std::string, TriangleMesh> stl_cache;
  std::vector<ArmLinkMesh> out;
  const auto& links = model.links();
  for (size_t li = 0; li < links.size(); ++li) {
    for (const CollisionGeometry& c : links[li].collisions) {
      ArmLinkMesh m;
      m.link = links[li].name;
      m.link_index = static_cast<int>(li);
      m.T_link_mesh = c.T_link_geometry;
      m.mesh = geometry_mesh(c, &stl_cache);
      if (simplify_cell_m > 0.0) m.mesh = simplify_by_clustering(m.mesh, simplify_cell_m);
      out.push_back(std::move(m));
    }
  }
  return out;
}

std::vector<slam::Isometry3> T_world_link_meshes(const ArmModel& model, const std::vector<ArmLinkMesh>& meshes,
                                                 const JointVector& q) {
  const std::vector<slam::Isometry3> T_base_links = model.T_base_links(q);
  std::vector<slam::Isometry3> out;
  out.reserve(meshes.size());
  for (const ArmLinkMesh& m : meshes) {
    if (m.link_index < 0 || m.link_index >= static_cast<int>(T_base_links.size()))
      throw ArmError("link mesh '" + m.link + "' names link index " + std::to_string(m.link_index) +
                     ", which the arm model does not have");
    out.push_back(model.T_world_base() * T_base_links[static_cast<size_t>(m.link_index)] * m.T_link_mesh);
  }
  return out;
}

render::MeshData arm_render_mesh(const TriangleMesh& mesh, const Eigen::Vector3f& colour) {
  render::MeshData d;
  d.positions.reserve(3 * mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<size_t>(t[2])];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0.0)) continue;  // degenerate: no facet to shade
    const Eigen::Vector3f nf = (n / len).cast<float>();
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      d.indices.push_back(static_cast<uint32_t>(d.positions.size()));
      d.positions.push_back(p->cast<float>());
      d.normals.push_back(nf);
      d.colours.push_back(colour);
    }
  }
  return d;
}

}  // namespace activemap::hw::arm
