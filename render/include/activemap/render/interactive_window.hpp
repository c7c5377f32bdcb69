#pragma once
// A resizable GLFW window for `activemap view`: shows one BGR frame of the window's size
// per call and hands back the mouse clicks and keys since the last one. Like WindowViewer
// it makes its GLX context current only inside its calls, so the renderers' EGL contexts
// in the same thread keep working. Needs an X display (DISPLAY), e.g. under xvfb-run.
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace activemap::render {

struct WindowInput {
  enum class Kind { left_click, right_click, key };
  Kind kind = Kind::key;
  double x = 0.0, y = 0.0;  // clicks: framebuffer pixel (x right, y down)
  std::string key;          // keys: "a".."z", "0".."9", "space", "escape", ".", "f1".."f12", ...
};

class InteractiveWindow {
 public:
  // Throws RenderError when no display is available or the window cannot be made.
  InteractiveWindow(int width, int height, const std::string& title);
  ~InteractiveWindow();
  InteractiveWindow(const InteractiveWindow&) = delete;
  InteractiveWindow& operator=(const InteractiveWindow&) = delete;

  // The drawable size in pixels now (it follows the user's resizing).
  cv::Size framebuffer_size() const;
  // Draws `bgr` (CV_8UC3; scaled when it is not the framebuffer's size), swaps and polls
  // the window's events. drawn, when given, receives the window's pixels as drawn (BGR),
  // read back before the swap. Throws RenderError on a bad frame or a GL error.
  void show(const cv::Mat& bgr, cv::Mat* drawn = nullptr);
  // Clicks and keys since the last call, in order.
  std::vector<WindowInput> take_input();
  // The user closed the window (its close button).
  bool close_requested() const;
  void set_title(const std::string& title);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace activemap::render
