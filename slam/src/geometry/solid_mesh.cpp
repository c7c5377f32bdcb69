#include "activemap/slam/geometry/solid_mesh.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace activemap::slam {

namespace {
void add_quad(SolidMesh& m, const Eigen::Vector3f& c, const Eigen::Vector3f& u_axis,
              const Eigen::Vector3f& v_axis, float su, float sv, float tile) {
  // Quad centred at c spanning +-u_axis, +-v_axis; normal = u x v (outward).
  const Eigen::Vector3f n = u_axis.cross(v_axis).normalized();
  const float ru = tile > 0 ? 2.0f * su / tile : 1.0f, rv = tile > 0 ? 2.0f * sv / tile : 1.0f;
  const auto base = static_cast<uint32_t>(m.positions.size());
  const float us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    m.positions.push_back(c + us[k] * u_axis + vs[k] * v_axis);
    m.normals.push_back(n);
    m.uvs.emplace_back(0.5f * (us[k] + 1.0f) * ru, 0.5f * (1.0f - vs[k]) * rv);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}
}  // namespace

SolidMesh box_mesh(const Eigen::Vector3d& h, double texture_tile_m) {
  SolidMesh m;
  const float x = static_cast<float>(h.x()), y = static_cast<float>(h.y()),
              z = static_cast<float>(h.z()), t = static_cast<float>(texture_tile_m);
  using V = Eigen::Vector3f;
  add_quad(m, V(0, 0, z), V(x, 0, 0), V(0, y, 0), x, y, t);    // top +z
  add_quad(m, V(0, 0, -z), V(0, y, 0), V(x, 0, 0), y, x, t);   // bottom -z
  add_quad(m, V(x, 0, 0), V(0, y, 0), V(0, 0, z), y, z, t);    // +x
  add_quad(m, V(-x, 0, 0), V(0, -y, 0), V(0, 0, z), y, z, t);  // -x
  add_quad(m, V(0, y, 0), V(-x, 0, 0), V(0, 0, z), x, z, t);   // +y
  add_quad(m, V(0, -y, 0), V(x, 0, 0), V(0, 0, z), x, z, t);   // -y
  return m;
}

SolidMesh cylinder_mesh(double radius, double half_height, int segments, double texture_tile_m) {
  SolidMesh m;
  const float r = static_cast<float>(radius), h = static_cast<float>(half_height);
  const float circumference = static_cast<float>(2.0 * std::numbers::pi * radius);
  const float tile = static_cast<float>(texture_tile_m);
  const float u_rep = tile > 0 ? circumference / tile : 1.0f;
  const float v_rep = tile > 0 ? 2.0f * h / tile : 1.0f;
  // Side: segments + 1 columns so the texture seam has its own vertices.
  for (int i = 0; i <= segments; ++i) {
    const float a = static_cast<float>(2.0 * std::numbers::pi * i / segments);
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0.0f);
    const float u = u_rep * static_cast<float>(i) / static_cast<float>(segments);
    m.positions.emplace_back(r * n.x(), r * n.y(), -h);
    m.normals.push_back(n);
    m.uvs.emplace_back(u, v_rep);
    m.positions.emplace_back(r * n.x(), r * n.y(), h);
    m.normals.push_back(n);
    m.uvs.emplace_back(u, 0.0f);
  }
  for (int i = 0; i < segments; ++i) {
    const auto b = static_cast<uint32_t>(2 * i);
    for (uint32_t k : {b, b + 2, b + 3, b, b + 3, b + 1}) m.indices.push_back(k);
  }
  // Caps: a centre vertex and a ring each.
  for (const float sign : {1.0f, -1.0f}) {
    const auto centre = static_cast<uint32_t>(m.positions.size());
    const Eigen::Vector3f n(0, 0, sign);
    m.positions.emplace_back(0.0f, 0.0f, sign * h);
    m.normals.push_back(n);
    const float cap_rep = tile > 0 ? 2.0f * r / tile : 1.0f;
    m.uvs.emplace_back(0.5f * cap_rep, 0.5f * cap_rep);
    for (int i = 0; i < segments; ++i) {
      const float a = static_cast<float>(2.0 * std::numbers::pi * i / segments);
      m.positions.emplace_back(r * std::cos(a), r * std::sin(a), sign * h);
      m.normals.push_back(n);
      m.uvs.emplace_back(0.5f * cap_rep * (1.0f + std::cos(a)),
                         0.5f * cap_rep * (1.0f - std::sin(a)));
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t a = centre + 1 + static_cast<uint32_t>(i);
      const uint32_t b = centre + 1 + static_cast<uint32_t>((i + 1) % segments);
      if (sign > 0) {
        for (uint32_t k : {centre, a, b}) m.indices.push_back(k);
      } else {
        for (uint32_t k : {centre, b, a}) m.indices.push_back(k);
      }
    }
  }
  return m;
}

}  // namespace activemap::slam
