#pragma once
// What the viewer's HUD says and where: the information panel (frame rate, per-stage
// times, frame, tracking state, modes) in the window's top-left corner, the key help at the
// bottom, and a label per map object (class and size) above its top centre in the image.
// Text only, positions in window pixels; hud_draw.hpp draws it with the bitmap font.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/map/object_map.hpp"
#include "letterbox.hpp"

namespace activemap::app::view {

struct HudStats {
  std::string source;            // "sim:default.yaml orbit", "tum:DIR", ...
  double fps = 0.0;              // drawn frames per second (the last second)
  double camera_ms = 0.0, track_ms = 0.0, map_ms = 0.0, physics_ms = 0.0, composite_ms = 0.0, hud_ms = 0.0;  // last frame
  bool cached = false;           // the frame came from the cache (no tracking or mapping)
  long frame_index = 0;          // the source frame shown
  std::optional<size_t> frames;  // the source's length, when known
  int loop = 1;                  // pass over a finite source
  bool paused = false;
  std::string pose_state;        // the pose source's state: "tracking", "lost", "truth", ...
  std::string occlusion;         // map | depth | none
  std::string model;             // the model a click drops
  int model_number = 1, models = 1;
  int bodies = 0, map_objects = 0;
  std::string message;           // the last action's result, "" when none
};

struct HudText {
  cv::Point at;  // top-left of the first glyph, window px
  std::string text;
  cv::Vec3b colour{255, 255, 255};  // BGR
};

struct HudBox {
  enum class Kind { panel, help, label };
  Kind kind = Kind::panel;
  cv::Rect rect;  // the darkened background, window px
  std::vector<HudText> texts;
  std::optional<cv::Point> anchor;  // label: the object's projected top centre
  int object_id = -1;               // label
};

// The panel's lines for these figures.
std::vector<std::string> hud_panel_lines(const HudStats& stats);
// "space/p pause  n step  ..." from the key bindings.
std::string hud_help_line();
// "cup 8.0x8.0x10.0 cm": class and full size (cuboid: x, y, z extents; cylinder: diameter
// twice, height).
std::string object_label_text(const slam::MapObject& object);

struct LabelAnchor {
  int object_id = -1;
  cv::Point window_px;
  std::string text;
};
// Each valid map object whose top centre (the centre plus its half height along its own z)
// is in front of the camera and inside the image: the window pixel of that point.
std::vector<LabelAnchor> label_anchors(const slam::ObjectMap& map, const slam::PinholeCamera& K,
                                       const slam::Isometry3& T_world_camera, const Letterbox& box);

struct HudLayoutOptions {
  bool panel = true, help = true, labels = true;
  int padding = 3;  // px around the text
};
// Boxes inside the window: the panel top-left, the help line bottom-left (wrapped at its
// double spaces to the window's width), each label
// centred above its anchor, moved down (then skipped) where it would cover the panel or
// an earlier label.
std::vector<HudBox> layout_hud(const std::vector<std::string>& panel_lines, const std::string& help_line,
                               const std::vector<LabelAnchor>& labels, cv::Size window,
                               const HudLayoutOptions& options = {});

}  // namespace activemap::app::view
