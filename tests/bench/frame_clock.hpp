#pragma once
// One frame's processing time on the calling thread: wall clock and the thread's CPU time
// (ms), the same two clocks slam::tracking::TrackResult reports (track_ms, track_cpu_ms).
#include <chrono>
#include <ctime>

namespace activemap::bench {

struct FrameTime {
  double wall_ms = 0.0;
  double cpu_ms = 0.0;
};

class FrameClock {
 public:
  FrameClock() : wall0_(std::chrono::steady_clock::now()), cpu0_ms_(thread_cpu_ms()) {}
  FrameTime elapsed() const {
    return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0_).count(),
            thread_cpu_ms() - cpu0_ms_};
  }

 private:
  static double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ms_;
};

}  // namespace activemap::bench
