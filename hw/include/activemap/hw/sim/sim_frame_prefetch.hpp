#pragma once
// The simulated camera rendering ahead (`activemap ar` over the simulated desk): a thread of
// its own makes a SimCamera and renders frame i + 1 (camera, sensor noise) while the caller
// composites and writes frame i. The frames are those of SimCamera::capture(pose_i, i,
// i / fps) in order, bit for bit; the camera's EGL context lives and dies on that thread.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "activemap/hw/sim/sim_camera.hpp"

namespace activemap::hw::sim {

class SimFramePrefetch {
 public:
  // Throws what SimCamera's constructor throws (no GL, an unreadable texture).
  SimFramePrefetch(const Scene& scene, const SimCameraOptions& options,
                   std::vector<slam::Isometry3> T_world_camera, double fps, size_t ahead = 2);
  ~SimFramePrefetch();
  SimFramePrefetch(const SimFramePrefetch&) = delete;
  SimFramePrefetch& operator=(const SimFramePrefetch&) = delete;

  // The next frame (0, 1, ... in order); rethrows a capture's exception. Past the last pose:
  // std::out_of_range.
  SimFrame next();
  // The camera's GL_RENDERER string (read on its thread when it was made).
  const std::string& renderer_name() const { return renderer_name_; }

 private:
  void run(const Scene& scene, const SimCameraOptions& options);

  std::vector<slam::Isometry3> poses_;
  std::string renderer_name_;
  double fps_;
  size_t ahead_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<SimFrame> ready_;
  std::exception_ptr error_;
  bool started_ = false, stop_ = false;
  size_t taken_ = 0;
  std::thread worker_;
};

}  // namespace activemap::hw::sim
