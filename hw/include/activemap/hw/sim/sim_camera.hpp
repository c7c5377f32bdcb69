#pragma once
// The simulated wrist RGB-D camera: renders the scene (EGL offscreen) from a camera pose
// and applies the sensor and detector models. Instance ids: object i of the scene has id
// i + 1, the desk has kDeskInstanceId, every arm link kArmInstanceId, nothing is 0.
// The scene drawn is its current state: the objects where set_object_pose put them (at
// first where the scene file stands them), hidden ones left out, and, once set_arm was
// called, the arm's link meshes (hw/arm/arm_link_meshes.hpp) at the joints last given.
// Without set_arm and the object setters the frames are those of the static scene.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/hw/arm/joint_types.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/slam/frames/detection.hpp"
#include "activemap/slam/frames/rgbd_frame.hpp"
#include "activemap/slam/seed_mix.hpp"

namespace activemap::hw::arm {
class ArmModel;
}
namespace activemap::hw::replay {
class FastestDetDetector;
}

namespace activemap::hw::sim {

inline constexpr uint16_t kDeskInstanceId = 65535;
inline constexpr uint16_t kArmInstanceId = 65534;  // every arm link (never detected)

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

// The frame as a camera gives it (noisy colour and depth, intrinsics, time, detections): what
// the sessions may see of a simulated frame.
slam::RgbdFrame to_rgbd_frame(const SimFrame& f);

struct SimCameraOptions {
  bool sensor_noise = true;    // and the scene's sensor_noise.enabled
  bool detector_noise = true;  // and the scene's detector.enabled
  bool masks = true;
  std::optional<uint64_t> seed;  // overrides the scene's sensor and detector seeds
  std::optional<DetectorModel> detector_model;  // overrides the scene's detector.model
};

class SimCamera {
 public:
  // Loads the scene's textures and meshes into a renderer of its own. Throws
  // render::RenderError (no GL) or std::runtime_error (unreadable texture).
  explicit SimCamera(const Scene& scene, SimCameraOptions options = {});
  ~SimCamera();

  // Renders frame `index` (its noise is seeded by the scene seed and the index) of the
  // current scene (arm included when set).
  SimFrame capture(const slam::Isometry3& T_world_camera, uint64_t index, double timestamp = 0.0);
  // The current scene (arm, moved and hidden objects) from any camera, as rendered: no
  // sensor noise, no detections (e.g. an observer camera beside the arm).
  render::RenderFrame render_view(const render::RenderCamera& camera);

  // Loads the arm's link meshes; the arm is drawn from now on, at model.home() until
  // set_arm_joints. `model` must outlive this camera. Throws arm::ArmError (unreadable STL).
  void set_arm(const arm::ArmModel& model);
  // Where the arm is drawn (rad, model.dof() values); arm::ArmError on a wrong size, a
  // std::logic_error before set_arm.
  void set_arm_joints(const arm::JointVector& q);
  bool has_arm() const { return arm_model_ != nullptr; }
  // Object i's solid centre pose (as Scene::T_world_object(i)); a mesh object keeps its
  // T_object_mesh. std::out_of_range on a bad index.
  void set_object_pose(size_t i, const slam::Isometry3& T_world_object);
  // Hidden objects are not drawn (e.g. put away after a pick). std::out_of_range on a bad index.
  void set_object_visible(size_t i, bool visible);

  const Scene& scene() const { return scene_; }
  std::string renderer_name() const { return renderer_->renderer_name(); }
  // Class name by instance id (empty for the desk and for nothing).
  const std::vector<std::string>& class_of_id() const { return class_of_id_; }
  // The detector model the frames' detections come from (the scene's or the override).
  DetectorModel detector_model() const;

 private:
  Scene scene_;
  SimCameraOptions options_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  std::vector<std::string> class_of_id_;
  std::vector<render::RenderItem> scene_items_;  // the desk, then object i at 1 + i
  std::vector<bool> object_visible_;
  const arm::ArmModel* arm_model_ = nullptr;
  struct ArmMeshes;
  std::unique_ptr<ArmMeshes> arm_;
  arm::JointVector arm_q_;
  std::unique_ptr<replay::FastestDetDetector> onnx_;  // model onnx: loaded at the first capture

  void update_items();  // the renderer's items from the current state
};

// A stable 64-bit mix of a seed and a stream/frame number (splitmix64).
using slam::mix_seed;

}  // namespace activemap::hw::sim
