#pragma once
// A MeshData uploaded to the GPU: one interleaved vertex buffer
// (position 3, normal 3, uv 2, colour 3 floats) and an index buffer.
#include <GL/glcorearb.h>

#include "activemap/render/mesh_data.hpp"

namespace activemap::render {

class GlMesh {
 public:
  explicit GlMesh(const MeshData& mesh);  // throws RenderError on an invalid mesh
  ~GlMesh();
  GlMesh(const GlMesh&) = delete;
  GlMesh& operator=(const GlMesh&) = delete;
  void draw() const;

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLsizei index_count_ = 0;
};

}  // namespace activemap::render
