#include "activemap/hw/sim/sim_frame_prefetch.hpp"

#include <stdexcept>
#include <string>

namespace activemap::hw::sim {

SimFramePrefetch::SimFramePrefetch(const Scene& scene, const SimCameraOptions& options,
                                   std::vector<slam::Isometry3> T_world_camera, double fps, size_t ahead)
    : poses_(std::move(T_world_camera)), fps_(fps), ahead_(ahead < 1 ? 1 : ahead) {
  worker_ = std::thread([this, &scene, &options] { run(scene, options); });
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return started_; });  // the camera exists (or failed)
  if (error_ && ready_.empty()) {
    lock.unlock();
    worker_.join();
    std::rethrow_exception(error_);
  }
}

SimFramePrefetch::~SimFramePrefetch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void SimFramePrefetch::run(const Scene& scene, const SimCameraOptions& options) {
  std::unique_ptr<SimCamera> camera;
  try {
    camera = std::make_unique<SimCamera>(scene, options);  // scene/options: the constructor's
    renderer_name_ = camera->renderer_name();
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
    started_ = true;
    changed_.notify_all();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    started_ = true;
  }
  changed_.notify_all();
  for (size_t i = 0; i < poses_.size(); ++i) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || ready_.size() < ahead_; });
      if (stop_) return;
    }
    try {
      SimFrame f = camera->capture(poses_[i], static_cast<uint64_t>(i), static_cast<double>(i) / fps_);
      std::lock_guard<std::mutex> lock(mutex_);
      ready_.push_back(std::move(f));
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      changed_.notify_all();
      return;
    }
    changed_.notify_all();
  }
}

SimFrame SimFramePrefetch::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (taken_ >= poses_.size())
    throw std::out_of_range("SimFramePrefetch: no frame " + std::to_string(taken_) + " (" +
                            std::to_string(poses_.size()) + " poses)");
  changed_.wait(lock, [&] { return !ready_.empty() || error_; });
  if (ready_.empty()) std::rethrow_exception(error_);
  SimFrame f = std::move(ready_.front());
  ready_.pop_front();
  ++taken_;
  lock.unlock();
  changed_.notify_all();
  return f;
}

}  // namespace activemap::hw::sim
