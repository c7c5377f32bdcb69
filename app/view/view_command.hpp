#pragma once
// activemap view: the interactive AR viewer (docs/ar.md, "The interactive viewer"). A
// resizable GLFW window over any frame source `ar` takes (the simulated desk along a path,
// a TUM folder, a ROS 1 bag, a live OpenNI2 camera), at the source's rate until closed:
// click to drop a glTF model on the surface under the cursor, right-click to push the
// nearest one, keys for pause / step / reset / models / occlusion / wireframe / labels /
// HUD / screenshot. `--events FILE` scripts the same clicks and keys (event_script.hpp).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "../commands.hpp"

namespace activemap::app {

struct ViewCommandOptions {
  // Input, as `ar` selects it: the simulated desk (--scene, or the scene of --run) ...
  std::filesystem::path scene, run, map;  // --map / --run's map.json: the map (else built from the frames)
  std::string path = "orbit";             // simulator: camera_path name
  int frames = 0;                         // simulator: frames of the path (0: its default)
  bool no_noise = false;
  // ... or recorded / live frames.
  std::filesystem::path tum;
  BagOptions bag;
  bool live = false;
  std::string live_device;
  std::string intrinsics;
  int stride = 1, max_frames = 0;
  std::string detector;              // FastestDet for recorded frames (default onnx)
  std::filesystem::path detections;  // or a folder of detection files
  std::string poses;                 // simulator: truth (default) | tracked | arm; recorded: tracked (default) | groundtruth
  std::optional<uint64_t> seed;
  // Models.
  std::vector<std::filesystem::path> models;  // --model, repeatable; the m key cycles them
  double size_m = 0.12, density = 400.0;
  double drop_height_m = 0.02;  // released this far above the clicked surface
  double push_mps = 0.5;        // right click: the nearest body's velocity change along the view
  // Viewer.
  std::string occlusion;  // map | depth | none; default: map (simulator), depth (recorded)
  bool wireframe = false, no_labels = false, no_hud = false, start_paused = false;
  double fps = 0.0;       // 0: the source's rate (its timestamps); else this rate
  bool unpaced = false;   // as fast as it goes (frame rate measurements)
  std::string window_size;  // "WxH" (default: the camera's size)
  std::filesystem::path events;  // the event script
  long max_draws = 0;            // close after this many drawn frames (0: never)
  size_t cache_frames = 2000;    // frames kept for looping
  bool prepare = false;          // the whole first pass before the window opens (view_frames.hpp prepare)
  std::filesystem::path out = "runs/view";  // screenshots, view.json, view_frames.csv
};

int run_view(const ViewCommandOptions& options);

}  // namespace activemap::app
