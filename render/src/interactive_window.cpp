#include "activemap/render/interactive_window.hpp"

#include <EGL/egl.h>
#define GLFW_INCLUDE_NONE
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "activemap/render/render_error.hpp"
#include "activemap/render/window_viewer.hpp"

namespace activemap::render {

namespace {

void release_egl_context() {
  if (eglGetCurrentContext() != EGL_NO_CONTEXT)
    eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

// GLFW key code -> the viewer's key name ("" for keys it has no name for).
std::string key_name(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, static_cast<char>('a' + (key - GLFW_KEY_A)));
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, static_cast<char>('0' + (key - GLFW_KEY_0)));
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "f" + std::to_string(key - GLFW_KEY_F1 + 1);
  switch (key) {
    case GLFW_KEY_SPACE: return "space";
    case GLFW_KEY_ESCAPE: return "escape";
    case GLFW_KEY_PERIOD: return ".";
    case GLFW_KEY_COMMA: return ",";
    case GLFW_KEY_ENTER: return "enter";
    case GLFW_KEY_TAB: return "tab";
    case GLFW_KEY_LEFT: return "left";
    case GLFW_KEY_RIGHT: return "right";
    default: return "";
  }
}

}  // namespace

struct InteractiveWindow::Impl {
  GLFWwindow* window = nullptr;
  GLuint texture = 0, read_fbo = 0;
  int tex_w = 0, tex_h = 0;
  std::vector<WindowInput> input;

  static Impl& of(GLFWwindow* w) { return *static_cast<Impl*>(glfwGetWindowUserPointer(w)); }
  // Cursor position (screen coordinates) -> framebuffer pixel.
  cv::Point2d cursor_px() const {
    double cx = 0, cy = 0;
    glfwGetCursorPos(window, &cx, &cy);
    int ww = 1, wh = 1, fw = 1, fh = 1;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &fw, &fh);
    return {cx * fw / std::max(ww, 1), cy * fh / std::max(wh, 1)};
  }
};

InteractiveWindow::InteractiveWindow(int width, int height, const std::string& title)
    : impl_(std::make_unique<Impl>()) {
  if (width <= 0 || height <= 0) throw RenderError("window size must be positive");
  std::string why;
  if (!window_display_available(&why)) throw RenderError(why);
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  release_egl_context();
  impl_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!impl_->window) throw RenderError("cannot open a window (GLFW could not create it on this display)");
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  glfwSetMouseButtonCallback(impl_->window, [](GLFWwindow* w, int button, int action, int) {
    if (action != GLFW_PRESS || (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT)) return;
    Impl& s = Impl::of(w);
    const cv::Point2d p = s.cursor_px();
    s.input.push_back({button == GLFW_MOUSE_BUTTON_LEFT ? WindowInput::Kind::left_click
                                                        : WindowInput::Kind::right_click,
                       p.x, p.y, ""});
  });
  glfwSetKeyCallback(impl_->window, [](GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    const std::string name = key_name(key);
    if (!name.empty()) Impl::of(w).input.push_back({WindowInput::Kind::key, 0.0, 0.0, name});
  });
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(0);
  glGenTextures(1, &impl_->texture);
  glGenFramebuffers(1, &impl_->read_fbo);
  glfwMakeContextCurrent(nullptr);
}

InteractiveWindow::~InteractiveWindow() {
  if (!impl_->window) return;
  release_egl_context();
  glfwMakeContextCurrent(impl_->window);
  if (impl_->read_fbo) glDeleteFramebuffers(1, &impl_->read_fbo);
  if (impl_->texture) glDeleteTextures(1, &impl_->texture);
  glfwMakeContextCurrent(nullptr);
  glfwDestroyWindow(impl_->window);
  glfwPollEvents();  // let the X server see the window go
}

cv::Size InteractiveWindow::framebuffer_size() const {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(impl_->window, &fw, &fh);
  return {fw, fh};
}

void InteractiveWindow::show(const cv::Mat& bgr, cv::Mat* drawn) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw RenderError("window frame must be non-empty 8-bit BGR");
  Impl& s = *impl_;
  release_egl_context();
  glfwMakeContextCurrent(s.window);
  const cv::Mat img = bgr.isContinuous() ? bgr : bgr.clone();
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
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Image row 0 is the texture's first row; the window's row 0 is at the bottom: flip.
  glBlitFramebuffer(0, 0, img.cols, img.rows, 0, fh, fw, 0, GL_COLOR_BUFFER_BIT,
                    img.cols == fw && img.rows == fh ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  if (drawn && fw > 0 && fh > 0) {
    glFinish();
    cv::Mat flipped(fh, fw, CV_8UC3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, fw, fh, GL_BGR, GL_UNSIGNED_BYTE, flipped.data);
    cv::flip(flipped, *drawn, 0);
  }
  const GLenum err = glGetError();
  glfwSwapBuffers(s.window);
  glfwPollEvents();
  glfwMakeContextCurrent(nullptr);
  if (err != GL_NO_ERROR) throw RenderError("OpenGL error " + std::to_string(err) + " in the window");
}

std::vector<WindowInput> InteractiveWindow::take_input() {
  glfwPollEvents();
  std::vector<WindowInput> out;
  out.swap(impl_->input);
  return out;
}

bool InteractiveWindow::close_requested() const { return glfwWindowShouldClose(impl_->window) == GLFW_TRUE; }

void InteractiveWindow::set_title(const std::string& title) { glfwSetWindowTitle(impl_->window, title.c_str()); }

}  // namespace activemap::render
