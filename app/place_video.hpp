#pragma once
// The placement video (issue 8): the physics grasp world drawn by render/ from a fixed
// camera behind and above the arm's base, looking over the desk (left in the image is left
// as seen from the arm): the desk, the true objects at their physics poses (boxes and
// cylinders in class colours) and the gripper (the palm and the two pads as boxes), one frame
// per call, written by render::VideoWriter (H.264 .mp4, or MJPG .avi).
// Given the arm (the manipulator whose readings drive it and its model), the frame is the
// simulator's own rendering instead (issue 16): a hw::sim::SimCamera of the scene (desk and
// object textures, mesh objects) with the arm's link meshes at the manipulator's joint
// readings, every present object at its physics pose, removed objects left out.
#include <filesystem>
#include <memory>
#include <vector>

#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/hw/manipulator.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/physics/grasp_world.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/render/video_writer.hpp"

namespace activemap::app {

class PlaceVideo {
 public:
  // Throws render::RenderError when no GL context or no video writer opens.
  // `arm` and `arm_model` (both or neither) must outlive the video; with them the arm is drawn.
  PlaceVideo(const hw::sim::Scene& scene, const hw::grasp::GripperGeometry& gripper,
             const std::filesystem::path& requested, double fps, const hw::Manipulator* arm = nullptr,
             const hw::arm::ArmModel* arm_model = nullptr);
  void add_frame(const physics::GraspWorld& world, double pad_front_z_m);
  void close() { writer_->close(); }
  // 8 frames evenly over the video, tiled 4 x 2 (kept as the video runs: every
  // sheet_every_s of simulated time, thinned to 8 at the end).
  cv::Mat contact_sheet() const;
  const render::VideoWriter& writer() const { return *writer_; }
  // Rendering time per frame so far (the render alone, not the encoding), s.
  double mean_render_s() const { return frames_ > 0 ? render_s_ / frames_ : 0.0; }

 private:
  const hw::sim::Scene& scene_;
  hw::grasp::GripperGeometry gripper_;
  const hw::Manipulator* arm_ = nullptr;
  std::unique_ptr<hw::sim::SimCamera> sim_camera_;    // with the arm
  std::unique_ptr<render::OffscreenRenderer> renderer_;  // without: the flat-coloured solids
  render::RenderCamera camera_;
  double render_s_ = 0.0;
  long frames_ = 0;

  cv::Mat render_solids(const physics::GraspWorld& world, double pad_front_z_m);
  cv::Mat render_scene(const physics::GraspWorld& world);
  int cube_ = -1, cylinder_ = -1;  // unit solids (half extents 0.5)
  std::unique_ptr<render::VideoWriter> writer_;
  std::vector<cv::Mat> kept_;
  double next_keep_s_ = 0.0;
  static constexpr double kSheetEveryS = 2.0;
};

}  // namespace activemap::app
