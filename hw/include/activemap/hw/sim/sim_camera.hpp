#pragma once
// The simulated wrist RGB-D camera: renders the scene (EGL offscreen) from a camera pose
// and applies the sensor and detector models. Instance ids: object i of the scene has id
// i + 1, the desk has kDeskInstanceId, nothing is 0.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/hw/sim/scene.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/slam/frames/detection.hpp"
#include "activemap/slam/seed_mix.hpp"

namespace activemap::hw::sim {

inline constexpr uint16_t kDeskInstanceId = 65535;

struct SimFrame {
  double timestamp = 0.0;  // s
  uint64_t index = 0;
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();
  slam::PinholeCamera K;
  cv::Mat bgr;          // CV_8UC3, with RGB noise when enabled
  cv::Mat depth;        // CV_32F metres, 0 = invalid, with the depth model when enabled
  cv::Mat depth_clean;  // CV_32F metres as rendered (ground truth)
  cv::Mat ids;          // CV_16U instance ids (ground truth)
  std::vector<slam::Detection> detections;
};

struct SimCameraOptions {
  bool sensor_noise = true;    // and the scene's sensor_noise.enabled
  bool detector_noise = true;  // and the scene's detector.enabled
  bool masks = true;
  std::optional<uint64_t> seed;  // overrides the scene's sensor and detector seeds
};

class SimCamera {
 public:
  // Loads the scene's textures and meshes into a renderer of its own. Throws
  // render::RenderError (no GL) or std::runtime_error (unreadable texture).
  explicit SimCamera(const Scene& scene, SimCameraOptions options = {});
  ~SimCamera();

  // Renders frame `index` (its noise is seeded by the scene seed and the index).
  SimFrame capture(const slam::Isometry3& T_world_camera, uint64_t index, double timestamp = 0.0);

  const Scene& scene() const { return scene_; }
  std::string renderer_name() const { return renderer_->renderer_name(); }
  // Class name by instance id (empty for the desk and for nothing).
  const std::vector<std::string>& class_of_id() const { return class_of_id_; }

 private:
  Scene scene_;
  SimCameraOptions options_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::vector<std::string> class_of_id_;
};

// A stable 64-bit mix of a seed and a stream/frame number (splitmix64).
using slam::mix_seed;

}  // namespace activemap::hw::sim
