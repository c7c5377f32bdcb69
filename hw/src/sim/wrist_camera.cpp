#include "activemap/hw/sim/wrist_camera.hpp"

namespace activemap::hw::sim {

WristCamera::WristCamera(const Scene& scene, SimCameraOptions options, const SimArm& arm)
    : camera_(std::make_unique<SimCamera>(scene, options)), arm_(arm), scene_name_(scene.file.filename().string()) {}

WristCamera::~WristCamera() = default;

std::string WristCamera::name() const { return "sim:" + scene_name_ + " wrist camera"; }

slam::PinholeCamera WristCamera::intrinsics() const { return camera_->scene().camera.intrinsics; }

FrameRead WristCamera::next() {
  const slam::Isometry3 T_true = arm_.true_T_world_camera();
  const uint64_t index = next_index_++;
  SimFrame f = camera_->capture(T_true, index, arm_.time_s());
  truth_[index] = T_true;
  FrameRead r;
  r.kind = FrameRead::Kind::kFrame;
  r.index = index;
  r.frame = to_rgbd_frame(f);
  return r;
}

std::optional<slam::Isometry3> WristCamera::true_T_world_camera(uint64_t index) const {
  const auto it = truth_.find(index);
  if (it == truth_.end()) return std::nullopt;
  return it->second;
}

}  // namespace activemap::hw::sim
