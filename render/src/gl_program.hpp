#pragma once
// A linked GLSL program (vertex + fragment) with uniform look-up.
#include <GL/glcorearb.h>

#include <string>

namespace activemap::render {

class GlProgram {
 public:
  GlProgram(const std::string& vertex_src, const std::string& fragment_src);  // throws RenderError
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  void use() const;
  GLint uniform(const char* name) const;  // -1 when unused by the shader

 private:
  GLuint id_ = 0;
};

}  // namespace activemap::render
