#pragma once
// The mission session's two AR videos (issue 16): every frame the simulated desk as it is
// now (the true objects where physics has them, the arm at its joint readings) seen by the
// wrist camera (with its sensor noise) and by the scene's observer camera, each composited
// by render::ArCompositor: the virtual models where the AR physics world has them, hidden
// by the living map's solids and by the arm's own links (forward kinematics of the joint
// readings: what the robot knows of itself), with a caption line (the mission's phase).
// Writes wrist.mp4 and observer.mp4 (or .avi), keeps frames for the contact sheets, and
// optionally shows the observer composite in a GLFW window.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "activemap/hw/arm/arm_model.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/physics/world.hpp"
#include "activemap/render/ar_compositor.hpp"
#include "activemap/render/video_writer.hpp"
#include "activemap/render/window_viewer.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "ar_model.hpp"

namespace activemap::app {

struct MissionFrame {
  hw::arm::JointVector q;                 // the arm's joint readings, rad
  slam::ObjectMap map;                    // the living map now (held object at the hand)
  std::vector<render::ArInstance> models; // the virtual models now
  std::string caption;                    // the phase, for a person
  double time_s = 0.0;                    // mission clock
};

struct MissionVideoStats {
  int frames = 0;
  double wrist_capture_ms = 0.0, observer_render_ms = 0.0, compose_ms = 0.0;  // means per frame
};

class MissionVideo {
 public:
  // `camera` renders the desk (its arm set with set_arm); `model` the arm; both outlive this.
  // Throws render::RenderError when no video opens or no GL context can be made.
  MissionVideo(hw::sim::SimCamera& camera, const hw::arm::ArmModel& model, const hw::sim::Scene& scene,
               const std::filesystem::path& out_dir, double fps, bool window);
  ~MissionVideo();

  int add_model(const ArModel& model);  // the compositor's index of a virtual model
  // One frame of both videos. The camera's arm and objects must already be set to now.
  // False when the window was closed (the videos go on without it).
  bool add_frame(const MissionFrame& frame);
  void close();
  cv::Mat wrist_sheet() const;
  cv::Mat observer_sheet() const;
  const render::VideoWriter& wrist() const { return *wrist_; }
  const render::VideoWriter& observer() const { return *observer_; }
  MissionVideoStats stats() const;
  // The last wrist frame as the camera gave it (noise, detections), for the map.
  const hw::sim::SimFrame& last_wrist() const { return last_wrist_; }
  // The last frames (for tests and the report).
  const cv::Mat& last_observer() const { return last_observer_; }
  const cv::Mat& last_observer_mask() const { return last_observer_mask_; }

 private:
  hw::sim::SimCamera& camera_;
  const hw::arm::ArmModel& model_;
  const hw::sim::Scene& scene_;
  render::ArCompositor compositor_;
  std::vector<hw::arm::ArmLinkMesh> meshes_;
  std::vector<int> occluder_meshes_;
  render::RenderCamera observer_camera_;
  std::unique_ptr<render::VideoWriter> wrist_, observer_;
  std::unique_ptr<render::WindowViewer> window_;
  std::vector<cv::Mat> wrist_kept_, observer_kept_;
  cv::Mat last_observer_, last_observer_mask_;
  hw::sim::SimFrame last_wrist_;
  double next_keep_s_ = 0.0;
  uint64_t index_ = 0;
  double wrist_ms_ = 0.0, observer_ms_ = 0.0, compose_ms_ = 0.0;
};

}  // namespace activemap::app
