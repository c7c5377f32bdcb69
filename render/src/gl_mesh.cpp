#include "gl_mesh.hpp"

#include <vector>

#include "activemap/render/render_error.hpp"

namespace activemap::render {

GlMesh::GlMesh(const MeshData& m) {
  if (!m.valid()) throw RenderError("invalid mesh (empty, or attribute/index sizes disagree)");
  constexpr int kStride = 11;
  std::vector<float> v(m.positions.size() * kStride);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    float* o = &v[i * kStride];
    for (int k = 0; k < 3; ++k) o[k] = m.positions[i][k];
    for (int k = 0; k < 3; ++k) o[3 + k] = m.normals[i][k];
    o[6] = m.uvs.empty() ? 0.0f : m.uvs[i].x();
    o[7] = m.uvs.empty() ? 0.0f : m.uvs[i].y();
    for (int k = 0; k < 3; ++k) o[8 + k] = m.colours.empty() ? 1.0f : m.colours[i][k];
  }
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &ebo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  const GLsizei stride = kStride * sizeof(float);
  const int sizes[4] = {3, 3, 2, 3}, offsets[4] = {0, 3, 6, 8};
  for (GLuint a = 0; a < 4; ++a) {
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, sizes[a], GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsets[a] * sizeof(float)));
  }
  glBindVertexArray(0);
  index_count_ = static_cast<GLsizei>(m.indices.size());
}

GlMesh::~GlMesh() {
  if (ebo_) glDeleteBuffers(1, &ebo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void GlMesh::draw() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace activemap::render
