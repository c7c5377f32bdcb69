#include "activemap/slam/map/map_glb.hpp"

#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "activemap/slam/geometry/solid_mesh.hpp"
#include "activemap/slam/io/atomic_file.hpp"

namespace activemap::slam {

std::array<float, 3> class_colour(const std::string& class_name) {
  // A fixed palette indexed by a stable hash (FNV-1a) of the name.
  static constexpr std::array<std::array<float, 3>, 10> kPalette = {{{0.90f, 0.30f, 0.25f},
                                                                     {0.25f, 0.55f, 0.90f},
                                                                     {0.30f, 0.75f, 0.35f},
                                                                     {0.95f, 0.75f, 0.20f},
                                                                     {0.65f, 0.40f, 0.85f},
                                                                     {0.20f, 0.80f, 0.80f},
                                                                     {0.95f, 0.50f, 0.70f},
                                                                     {0.60f, 0.45f, 0.30f},
                                                                     {0.55f, 0.85f, 0.30f},
                                                                     {0.50f, 0.50f, 0.55f}}};
  uint32_t h = 2166136261u;
  for (unsigned char c : class_name) h = (h ^ c) * 16777619u;
  return kPalette[h % kPalette.size()];
}

namespace {
using nlohmann::json;

void append(std::vector<uint8_t>* buf, const void* data, size_t bytes) {
  const auto* p = static_cast<const uint8_t*>(data);
  buf->insert(buf->end(), p, p + bytes);
}
void pad(std::vector<uint8_t>* buf, uint8_t with) {
  while (buf->size() % 4) buf->push_back(with);
}
}  // namespace

std::vector<uint8_t> object_map_to_glb(const ObjectMap& map) {
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array(), meshes = json::array(), nodes = json::array(),
       materials = json::array();
  json children = json::array();
  std::map<std::string, int> material_of;
  auto add_view = [&](const void* data, size_t bytes, int target) {
    pad(&bin, 0);
    const size_t offset = bin.size();
    append(&bin, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return static_cast<int>(views.size()) - 1;
  };
  for (const MapObject& o : map.objects) {
    if (!valid_object(o)) continue;
    const SolidMesh m = o.shape == ObjectShape::cylinder ? cylinder_mesh(o.radius(), o.half_height(), 48)
                                                          : box_mesh(o.half_extents);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const auto& p : m.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const int pv = add_view(m.positions.data(), m.positions.size() * sizeof(Eigen::Vector3f), 34962);
    const int nv = add_view(m.normals.data(), m.normals.size() * sizeof(Eigen::Vector3f), 34962);
    const int iv = add_view(m.indices.data(), m.indices.size() * sizeof(uint32_t), 34963);
    const int n = static_cast<int>(m.positions.size());
    accessors.push_back({{"bufferView", pv}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"},
                         {"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}});
    accessors.push_back({{"bufferView", nv}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}});
    accessors.push_back({{"bufferView", iv}, {"componentType", 5125}, {"count", m.indices.size()}, {"type", "SCALAR"}});
    const int a0 = static_cast<int>(accessors.size()) - 3;
    auto [it, fresh] = material_of.try_emplace(o.class_name, static_cast<int>(materials.size()));
    if (fresh) {
      const auto c = class_colour(o.class_name);
      materials.push_back({{"name", o.class_name},
                           {"pbrMetallicRoughness",
                            {{"baseColorFactor", {c[0], c[1], c[2], 1.0}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}}});
    }
    meshes.push_back({{"name", o.class_name + "_" + std::to_string(o.id)},
                      {"primitives", {{{"attributes", {{"POSITION", a0}, {"NORMAL", a0 + 1}}}, {"indices", a0 + 2},
                                       {"material", it->second}}}}});
    const Eigen::Matrix4d T = o.T_world_object().matrix();
    json matrix = json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) matrix.push_back(T(r, c));  // glTF matrices are column-major
    nodes.push_back({{"name", o.class_name + "_" + std::to_string(o.id)}, {"mesh", static_cast<int>(meshes.size()) - 1},
                     {"matrix", matrix}, {"extras", {{"id", o.id}, {"shape", to_string(o.shape)}}}});
    children.push_back(static_cast<int>(nodes.size()) - 1);
  }
  // Root: world z-up -> glTF y-up, a -90 deg turn about x.
  nodes.push_back({{"name", "world_z_up"}, {"rotation", {-0.7071067811865476, 0.0, 0.0, 0.7071067811865476}},
                   {"children", children}});
  const int root = static_cast<int>(nodes.size()) - 1;
  pad(&bin, 0);
  json gltf = {{"asset", {{"version", "2.0"}, {"generator", "activemap"}}},
               {"scene", 0},
               {"scenes", {{{"nodes", {root}}}}},
               {"nodes", nodes}};
  if (!meshes.empty()) {
    gltf["meshes"] = meshes;
    gltf["materials"] = materials;
    gltf["accessors"] = accessors;
    gltf["bufferViews"] = views;
    gltf["buffers"] = {{{"byteLength", bin.size()}}};
  }
  std::string js = gltf.dump();
  while (js.size() % 4) js.push_back(' ');

  std::vector<uint8_t> out;
  const uint32_t total = 12 + 8 + static_cast<uint32_t>(js.size()) + (bin.empty() ? 0 : 8 + static_cast<uint32_t>(bin.size()));
  const uint32_t header[3] = {0x46546C67u, 2u, total};  // "glTF", version 2
  append(&out, header, sizeof header);
  const uint32_t json_chunk[2] = {static_cast<uint32_t>(js.size()), 0x4E4F534Au};  // "JSON"
  append(&out, json_chunk, sizeof json_chunk);
  append(&out, js.data(), js.size());
  if (!bin.empty()) {
    const uint32_t bin_chunk[2] = {static_cast<uint32_t>(bin.size()), 0x004E4942u};  // "BIN\0"
    append(&out, bin_chunk, sizeof bin_chunk);
    append(&out, bin.data(), bin.size());
  }
  return out;
}

void write_object_map_glb(const std::filesystem::path& file, const ObjectMap& map) {
  io::write_file_atomic(file, object_map_to_glb(map));
}

}  // namespace activemap::slam
