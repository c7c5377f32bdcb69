#include "activemap/hw/sim/obj_mesh_loader.hpp"

#include <tiny_obj_loader.h>

#include <map>
#include <tuple>

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::hw::sim {

ObjMesh load_obj_mesh(const std::filesystem::path& file) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (auto problem = slam::io::regular_file_problem(file, slam::io::kMaxModelFileBytes, "a mesh"))
    throw ObjLoadError("cannot load mesh " + *problem);
  if (!reader.ParseFromFile(file.string(), config)) {
    throw ObjLoadError("cannot load mesh " + file.string() + ": " +
                       (reader.Error().empty() ? "unreadable" : reader.Error()));
  }
  const auto& attrib = reader.GetAttrib();
  const auto& materials = reader.GetMaterials();
  ObjMesh out;
  render::MeshData& m = out.mesh;
  const bool has_uv = !attrib.texcoords.empty();
  const bool has_normals = !attrib.normals.empty();
  std::map<std::tuple<int, int, int, int>, uint32_t> vertex_of;  // (v, n, t, material)
  for (const auto& shape : reader.GetShapes()) {
    const auto& mesh = shape.mesh;
    for (size_t f = 0; f < mesh.num_face_vertices.size(); ++f) {
      if (mesh.num_face_vertices[f] != 3) continue;
      const int mat = f < mesh.material_ids.size() ? mesh.material_ids[f] : -1;
      for (int k = 0; k < 3; ++k) {
        const tinyobj::index_t idx = mesh.indices[3 * f + static_cast<size_t>(k)];
        if (idx.vertex_index < 0 ||
            static_cast<size_t>(3 * idx.vertex_index + 2) >= attrib.vertices.size())
          throw ObjLoadError("mesh " + file.string() + ": face index out of range");
        const auto key = std::make_tuple(idx.vertex_index, has_normals ? idx.normal_index : -1,
                                         has_uv ? idx.texcoord_index : -1, mat);
        auto it = vertex_of.find(key);
        if (it == vertex_of.end()) {
          const auto vi = static_cast<size_t>(idx.vertex_index);
          m.positions.emplace_back(attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1],
                                   attrib.vertices[3 * vi + 2]);
          Eigen::Vector3f n = Eigen::Vector3f::Zero();
          if (has_normals && idx.normal_index >= 0) {
            const auto ni = static_cast<size_t>(idx.normal_index);
            if (3 * ni + 2 < attrib.normals.size())
              n = {attrib.normals[3 * ni], attrib.normals[3 * ni + 1], attrib.normals[3 * ni + 2]};
          }
          m.normals.push_back(n);
          Eigen::Vector2f uv = Eigen::Vector2f::Zero();
          if (has_uv && idx.texcoord_index >= 0) {
            const auto ti = static_cast<size_t>(idx.texcoord_index);
            if (2 * ti + 1 < attrib.texcoords.size())
              uv = {attrib.texcoords[2 * ti], 1.0f - attrib.texcoords[2 * ti + 1]};
          }
          m.uvs.push_back(uv);
          Eigen::Vector3f c(0.8f, 0.8f, 0.8f);
          if (mat >= 0 && static_cast<size_t>(mat) < materials.size())
            c = {materials[mat].diffuse[0], materials[mat].diffuse[1], materials[mat].diffuse[2]};
          m.colours.push_back(c);
          it = vertex_of.emplace(key, static_cast<uint32_t>(m.positions.size() - 1)).first;
        }
        m.indices.push_back(it->second);
      }
    }
  }
  if (m.indices.empty()) throw ObjLoadError("mesh " + file.string() + " has no triangles");
  // Normals missing (or zero): area-weighted face normals per vertex.
  std::vector<Eigen::Vector3f> acc(m.positions.size(), Eigen::Vector3f::Zero());
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const auto a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const Eigen::Vector3f fn = (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[a]);
    acc[a] += fn;
    acc[b] += fn;
    acc[c] += fn;
  }
  for (size_t i = 0; i < m.normals.size(); ++i) {
    if (m.normals[i].squaredNorm() < 1e-12) m.normals[i] = acc[i];
    const float len = m.normals[i].norm();
    m.normals[i] = len > 1e-12f ? Eigen::Vector3f(m.normals[i] / len) : Eigen::Vector3f::UnitZ();
  }
  for (const auto& mat : materials) {
    if (mat.diffuse_texname.empty()) continue;
    const auto tex = file.parent_path() / mat.diffuse_texname;
    std::error_code ec;
    if (std::filesystem::exists(tex, ec)) {
      out.diffuse_texture = tex;
      break;
    }
  }
  return out;
}

void transform_mesh(render::MeshData* mesh, const Eigen::Affine3d& A) {
  const Eigen::Affine3f Af = A.cast<float>();
  const Eigen::Matrix3f N = Af.linear().inverse().transpose();
  for (auto& p : mesh->positions) p = Af * p;
  for (auto& n : mesh->normals) n = (N * n).normalized();
  if (A.linear().determinant() < 0) {  // mirrored: keep triangles counter-clockwise
    for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3)
      std::swap(mesh->indices[t + 1], mesh->indices[t + 2]);
  }
}

}  // namespace activemap::hw::sim
