// The GLFW viewer under xvfb-run (a virtual X server): opens, draws one frame that reads
// back as drawn, closes. Skipped only when xvfb-run is not installed. Without a display
// it fails with a clear message.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "activemap/render/render_error.hpp"
#include "activemap/render/window_viewer.hpp"

namespace {
std::pair<int, std::string> run(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return {-1, ""};
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int s = pclose(p);
  return {WIFEXITED(s) ? WEXITSTATUS(s) : -1, out};
}
}  // namespace

TEST(WindowViewer, OpensDrawsOneFrameAndClosesUnderXvfb) {
  if (run("command -v xvfb-run").first != 0) GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
  const auto [status, out] = run(std::string("xvfb-run -a -s '-screen 0 640x480x24' ") + WINDOW_PROBE);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("drew 1 frame"), std::string::npos) << out;
}

TEST(WindowViewer, NoDisplayIsAClearError) {
  unsetenv("DISPLAY");
  std::string why;
  EXPECT_FALSE(activemap::render::window_display_available(&why));
  EXPECT_NE(why.find("DISPLAY"), std::string::npos) << why;
  try {
    activemap::render::WindowViewer v(64, 48, "x");
    FAIL() << "a window opened without a display";
  } catch (const activemap::render::RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
}
