#pragma once
// `activemap view`'s input, selected as `ar` selects it: the frame source, its pose source,
// the detections and map builder (or the given map), the scene's lights (simulator), the
// world's up when known (+z: the arm's base frame). On bad input prints
// "activemap view: ..." and returns nullopt with the exit code in *rc.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "view_command.hpp"

namespace activemap::app::view {

struct ViewInputs {
  std::unique_ptr<hw::FrameSource> frames;
  std::unique_ptr<pipeline::PoseSource> poses;
  std::unique_ptr<hw::DetectionSource> detections;
  std::unique_ptr<pipeline::MapBuilder> builder;  // null with a given map
  slam::ObjectMap map;                            // the given map (else empty until built)
  bool map_given = false;
  std::optional<Eigen::Vector3d> up_world;        // +z for the simulated desk
  std::vector<render::DirectionalLight> lights;   // the scene's (simulator); empty: set from the first pose
  float ambient = 0.4f;
  bool simulated = false;
  std::string source_name, scene_name;            // for the title and the HUD
};

std::optional<ViewInputs> open_view_inputs(const ViewCommandOptions& options, int* rc);

}  // namespace activemap::app::view
