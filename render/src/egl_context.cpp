#include "activemap/render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cstdio>
#include <cstring>

#include "activemap/render/render_error.hpp"

namespace activemap::render {

namespace {
std::string egl_error_string(EGLint e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(e));
  return buf;
}

EGLDisplay open_surfaceless_display() {
  const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (exts && std::strstr(exts, "EGL_MESA_platform_surfaceless") && get_platform_display) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);  // fallback: whatever the default platform is
}
}  // namespace

EglContext::EglContext() {
  EGLDisplay display = open_surfaceless_display();
  if (display == EGL_NO_DISPLAY)
    throw RenderError("EGL: no display (is Mesa's libegl-mesa0 installed?)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    throw RenderError("EGL: eglInitialize failed, error " + egl_error_string(eglGetError()));
  if (!eglBindAPI(EGL_OPENGL_API))
    throw RenderError("EGL: cannot bind the desktop OpenGL API");

  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n = 0;
  const char* exts = eglQueryString(display, EGL_EXTENSIONS);
  const bool no_config = exts && std::strstr(exts, "EGL_KHR_no_config_context");
  if (!no_config) {
    if (!eglChooseConfig(display, config_attribs, &config, 1, &n) || n == 0)
      throw RenderError("EGL: no OpenGL-capable config");
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(display, no_config ? EGL_NO_CONFIG_KHR : config,
                                    EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT)
    throw RenderError("EGL: cannot create an OpenGL 3.3 core context, error " +
                      egl_error_string(eglGetError()));
  display_ = display;
  context_ = ctx;
  make_current();
}

EglContext::~EglContext() {
  if (context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  // The display stays initialised: other contexts in the process may share it.
}

void EglContext::make_current() const {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw RenderError("EGL: eglMakeCurrent failed, error " + egl_error_string(eglGetError()));
}

std::string EglContext::renderer_name() const {
  make_current();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string EglContext::gl_version() const {
  make_current();
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s ? s : "";
}

}  // namespace activemap::render
