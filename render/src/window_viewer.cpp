#include "activemap/render/window_viewer.hpp"

#include <EGL/egl.h>
#define GLFW_INCLUDE_NONE
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "activemap/render/render_error.hpp"

namespace activemap::render {

namespace {

std::string& glfw_last_error() {
  static std::string e;
  return e;
}

void on_glfw_error(int code, const char* description) {
  glfw_last_error() = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

// glfwInit once per process (glfwTerminate at exit).
bool init_glfw(std::string* why) {
  static std::once_flag once;
  static bool ok = false;
  std::call_once(once, [] {
    glfwSetErrorCallback(on_glfw_error);
    ok = glfwInit() == GLFW_TRUE;
    if (ok) std::atexit(glfwTerminate);
  });
  if (!ok && why) *why = "GLFW cannot initialise (" + glfw_last_error() + ")";
  return ok;
}

// A thread has one current context across EGL and GLX (libglvnd): release any EGL one.
void release_egl_context() {
  if (eglGetCurrentContext() != EGL_NO_CONTEXT)
    eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace

bool window_display_available(std::string* why) {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) {
    if (why) *why = "no display: DISPLAY is not set (run under xvfb-run, or drop --window)";
    return false;
  }
  return init_glfw(why);
}

struct WindowViewer::Impl {
  GLFWwindow* window = nullptr;
  GLuint texture = 0, read_fbo = 0;
  int tex_w = 0, tex_h = 0;
};

WindowViewer::WindowViewer(int width, int height, const std::string& title) : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0) throw RenderError("window size must be positive");
  std::string why;
  if (!window_display_available(&why)) throw RenderError(why);
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  release_egl_context();
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) throw RenderError("cannot open a window (" + glfw_last_error() + ")");
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(0);
  glGenTextures(1, &impl_->texture);
  glGenFramebuffers(1, &impl_->read_fbo);
  glfwMakeContextCurrent(nullptr);
}

WindowViewer::~WindowViewer() {
  if (!impl_->window) return;
  release_egl_context();
  glfwMakeContextCurrent(impl_->window);
  if (impl_->read_fbo) glDeleteFramebuffers(1, &impl_->read_fbo);
  if (impl_->texture) glDeleteTextures(1, &impl_->texture);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(impl_->window);
}

bool WindowViewer::show(const cv::Mat& bgr, cv::Mat* drawn) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw RenderError("window frame must be non-empty 8-bit BGR");
  Impl& s = *impl_;
  release_egl_context();
  glfwMakeContextCurrent(s.window);
  cv::Mat img = bgr.isContinuous() ? bgr : bgr.clone();
  glBindTexture(GL_TEXTURE_2D, s.texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (img.cols != s.tex_w || img.rows != s.tex_h) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, img.cols, img.rows, 0, GL_BGR, GL_UNSIGNED_BYTE, img.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    s.tex_w = img.cols;
    s.tex_h = img.rows;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, img.cols, img.rows, GL_BGR, GL_UNSIGNED_BYTE, img.data);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s.read_fbo);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.texture, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(s.window, &fw, &fh);
  glViewport(0, 0, fw, fh);
  // Image row 0 is the texture's first row; the window's row 0 is at the bottom: flip.
  glBlitFramebuffer(0, 0, img.cols, img.rows, 0, fh, fw, 0, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (drawn) {
    glFinish();
    cv::Mat rgb(fh, fw, CV_8UC3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, fw, fh, GL_BGR, GL_UNSIGNED_BYTE, rgb.data);
    cv::flip(rgb, *drawn, 0);
  }
  const GLenum err = glGetError();
  glfwSwapBuffers(s.window);
  glfwPollEvents();
  glfwMakeContextCurrent(nullptr);
  if (err != GL_NO_ERROR) throw RenderError("OpenGL error " + std::to_string(err) + " in the window");
  return glfwWindowShouldClose(s.window) == GLFW_FALSE;
}

}  // namespace activemap::render
