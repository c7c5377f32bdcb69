#pragma once
// A GLFW window that shows BGR frames (the AR compositor's output) at their own size: an
// extra view of the headless renderer. It needs an X display (DISPLAY), e.g. under
// xvfb-run. Each show() makes the window's GLX context current and releases it again, so
// the EGL contexts of the renderers in the same thread keep working.
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace activemap::render {

// True when a window can be opened; otherwise false with the reason (no DISPLAY, GLFW
// cannot connect to it, ...).
bool window_display_available(std::string* why);

class WindowViewer {
 public:
  // Throws RenderError with a clear message when no display is available or the window
  // cannot be made.
  WindowViewer(int width, int height, const std::string& title);
  ~WindowViewer();
  WindowViewer(const WindowViewer&) = delete;
  WindowViewer& operator=(const WindowViewer&) = delete;

  // Draws one frame (CV_8UC3, any size: scaled to the window) and swaps; returns false when
  // the user has closed the window. drawn, when given, receives the window's pixels as
  // drawn (BGR, window size), read back before the swap.
  bool show(const cv::Mat& bgr, cv::Mat* drawn = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace activemap::render
