#include "view_keys.hpp"

namespace activemap::app::view {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings = {
      {{"space", "p"}, ViewAction::toggle_pause, "pause / run"},
      {{"n", "."}, ViewAction::step, "one frame (paused)"},
      {{"r"}, ViewAction::reset, "remove the dropped models"},
      {{"m"}, ViewAction::next_model, "next --model"},
      {{"o"}, ViewAction::cycle_occlusion, "occlusion map / depth / none"},
      {{"w"}, ViewAction::toggle_wireframe, "map wireframe"},
      {{"l"}, ViewAction::toggle_labels, "object labels"},
      {{"h"}, ViewAction::toggle_hud, "information panel"},
      {{"s", "f12"}, ViewAction::screenshot, "screenshot (PNG)"},
      {{"escape", "q"}, ViewAction::quit, "quit"},
  };
  return bindings;
}

std::optional<ViewAction> action_for_key(const std::string& key_name) {
  for (const KeyBinding& b : key_bindings())
    for (const std::string& k : b.keys)
      if (k == key_name) return b.action;
  return std::nullopt;
}

std::string key_names() {
  std::string out;
  for (const KeyBinding& b : key_bindings())
    for (const std::string& k : b.keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace activemap::app::view
