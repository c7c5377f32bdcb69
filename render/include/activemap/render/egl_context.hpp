#pragma once
// A headless OpenGL 3.3 core context on the EGL surfaceless Mesa platform (no display,
// no window). Rendering goes to framebuffer objects.
#include <string>

namespace activemap::render {

class EglContext {
 public:
  EglContext();  // throws RenderError with the EGL error when no context can be made
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current() const;
  std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_version() const;

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace activemap::render
