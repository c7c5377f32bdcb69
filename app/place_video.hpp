#pragma once
// The placement video (issue 8): the physics grasp world drawn by render/ from a fixed
// camera behind and above the arm's base, looking over the desk (left in the image is left
// as seen from the arm): the desk, the true objects at their physics poses (boxes and
// cylinders in class colours) and the gripper (the palm and the two pads as boxes), one frame
// per call, written by render::VideoWriter (H.264 .mp4, or MJPG .avi).
#include <filesystem>
#include <memory>
#include <vector>

#include "activemap/hw/grasp/gripper_geometry.hpp"
#include "activemap/hw/sim/scene.hpp"
#include "activemap/physics/grasp_world.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/render/video_writer.hpp"

namespace activemap::app {

class PlaceVideo {
 public:
  // Throws render::RenderError when no GL context or no video writer opens.
  PlaceVideo(const hw::sim::Scene& scene, const hw::grasp::GripperGeometry& gripper,
             const std::filesystem::path& requested, double fps);
  void add_frame(const physics::GraspWorld& world, double pad_front_z_m);
  void close() { writer_->close(); }
  // 8 frames evenly over the video, tiled 4 x 2 (kept as the video runs: every
  // sheet_every_s of simulated time, thinned to 8 at the end).
  cv::Mat contact_sheet() const;
  const render::VideoWriter& writer() const { return *writer_; }

 private:
  const hw::sim::Scene& scene_;
  hw::grasp::GripperGeometry gripper_;
  render::OffscreenRenderer renderer_;
  render::RenderCamera camera_;
  int cube_ = -1, cylinder_ = -1;  // unit solids (half extents 0.5)
  std::unique_ptr<render::VideoWriter> writer_;
  std::vector<cv::Mat> kept_;
  double next_keep_s_ = 0.0;
  static constexpr double kSheetEveryS = 2.0;
};

}  // namespace activemap::app
