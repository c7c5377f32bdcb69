#pragma once
// The viewer's key bindings: key name -> action. The window (GLFW key codes) and the event
// script (`key NAME`) both go through these names.
#include <optional>
#include <string>
#include <vector>

namespace activemap::app::view {

enum class ViewAction {
  toggle_pause,      // space, p
  step,              // n, "." : one frame while paused
  reset,             // r: remove every dropped model
  next_model,        // m: cycle the --model files
  cycle_occlusion,   // o: map -> depth -> none
  toggle_wireframe,  // w: the map's solids as lines
  toggle_labels,     // l: the map objects' labels
  toggle_hud,        // h: the information panel
  screenshot,        // s, f12: the window as a PNG
  quit,              // escape, q
};

struct KeyBinding {
  std::vector<std::string> keys;
  ViewAction action;
  std::string what;  // for docs and messages
  std::string hint;  // one word for the HUD's key help
};

const std::vector<KeyBinding>& key_bindings();
std::optional<ViewAction> action_for_key(const std::string& key_name);
std::string key_names();  // "space, p, n, ., r, ..." for messages

}  // namespace activemap::app::view
