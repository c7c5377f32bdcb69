// Opens the GLFW viewer, draws one known frame, reads the window back and closes: exit 0
// and "drew 1 frame" when the window shows the frame. Run under xvfb-run by
// test_window_viewer.cpp.
#include <cstdio>
#include <exception>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "activemap/render/window_viewer.hpp"

int main() {
  try {
    cv::Mat img(120, 160, CV_8UC3, cv::Scalar(30, 60, 90));
    cv::rectangle(img, cv::Rect(0, 0, 80, 60), cv::Scalar(255, 0, 0), cv::FILLED);  // blue, top-left
    activemap::render::WindowViewer viewer(160, 120, "activemap probe");
    cv::Mat drawn;
    viewer.show(img, &drawn);
    if (drawn.size() != img.size()) {
      std::fprintf(stderr, "window is %dx%d, expected 160x120\n", drawn.cols, drawn.rows);
      return 1;
    }
    cv::Mat diff;
    cv::absdiff(drawn, img, diff);
    double max_diff = 0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    if (max_diff > 2) {
      std::fprintf(stderr, "window pixels differ from the frame by up to %.0f levels\n", max_diff);
      return 1;
    }
    std::printf("drew 1 frame\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "window probe: %s\n", e.what());
    return 1;
  }
}
