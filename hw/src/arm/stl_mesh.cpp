#include "activemap/hw/arm/stl_mesh.hpp"

#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "activemap/hw/arm/joint_types.hpp"

namespace activemap::hw::arm {
namespace {

// Merges vertices with identical coordinates (STL stores three per triangle).
class VertexMerger {
 public:
  explicit VertexMerger(TriangleMesh* mesh) : mesh_(mesh) {}
  int index(const Eigen::Vector3d& v) {
    const std::array<double, 3> key{v.x(), v.y(), v.z()};
    const auto [it, inserted] = ids_.emplace(key, static_cast<int>(mesh_->vertices.size()));
    if (inserted) mesh_->vertices.push_back(v);
    return it->second;
  }

 private:
  TriangleMesh* mesh_;
  std::map<std::array<double, 3>, int> ids_;
};

void add_triangle(const std::array<Eigen::Vector3d, 3>& v, VertexMerger* merger, TriangleMesh* mesh) {
  const Eigen::Vector3i t(merger->index(v[0]), merger->index(v[1]), merger->index(v[2]));
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return;  // degenerate
  mesh->triangles.push_back(t);
}

}  // namespace

TriangleMesh load_stl(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::string bytes;
  try {
    bytes = slam::io::read_regular_file(file, slam::io::kMaxModelFileBytes, "an STL mesh");
  } catch (const slam::io::FileInputError& e) {
    throw ArmError(std::string("cannot open STL mesh ") + e.what());
  }
  TriangleMesh mesh;
  VertexMerger merger(&mesh);

  bool binary = false;
  uint32_t n = 0;
  if (bytes.size() >= 84) {
    std::memcpy(&n, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50ull * n;  // many binary files also start with "solid"
  }
  if (binary) {
    for (uint32_t i = 0; i < n; ++i) {
      const char* rec = bytes.data() + 84 + 50ull * i + 12;  // skip the normal
      std::array<Eigen::Vector3d, 3> v;
      for (int k = 0; k < 3; ++k) {
        float f[3];
        std::memcpy(f, rec + 12 * k, 12);
        v[k] = Eigen::Vector3d(f[0], f[1], f[2]).cwiseProduct(scale);
      }
      add_triangle(v, &merger, &mesh);
    }
  } else if (bytes.rfind("solid", 0) == 0) {
    std::istringstream text(bytes);
    std::string word;
    std::array<Eigen::Vector3d, 3> v;
    int k = 0;
    while (text >> word) {
      if (word != "vertex") continue;
      double x, y, z;
      if (!(text >> x >> y >> z)) throw ArmError("bad vertex line in ASCII STL " + file.string());
      v[k++] = Eigen::Vector3d(x, y, z).cwiseProduct(scale);
      if (k == 3) {
        add_triangle(v, &merger, &mesh);
        k = 0;
      }
    }
  } else {
    throw ArmError("not an STL file (size does not match a binary STL, no 'solid' header): " +
                   file.string());
  }
  if (mesh.triangles.empty()) throw ArmError("STL mesh has no triangles: " + file.string());
  return mesh;
}

TriangleMesh simplify_by_clustering(const TriangleMesh& mesh, double cell_m) {
  if (cell_m <= 0.0) return mesh;
  std::map<std::array<long, 3>, int> cell_of;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  std::vector<int> remap(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const std::array<long, 3> key{std::lround(std::floor(v.x() / cell_m)), std::lround(std::floor(v.y() / cell_m)),
                                  std::lround(std::floor(v.z() / cell_m))};
    const auto [it, inserted] = cell_of.emplace(key, static_cast<int>(sums.size()));
    if (inserted) {
      sums.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[static_cast<size_t>(it->second)] += v;
    ++counts[static_cast<size_t>(it->second)];
    remap[i] = it->second;
  }
  TriangleMesh out;
  out.vertices.resize(sums.size());
  for (size_t i = 0; i < sums.size(); ++i) out.vertices[i] = sums[i] / counts[i];
  std::set<std::array<int, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i r(remap[static_cast<size_t>(t[0])], remap[static_cast<size_t>(t[1])],
                            remap[static_cast<size_t>(t[2])]);
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    std::array<int, 3> key{r[0], r[1], r[2]};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    out.triangles.push_back(r);
  }
  return out;
}

}  // namespace activemap::hw::arm
