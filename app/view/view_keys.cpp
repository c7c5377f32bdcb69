#include "view_keys.hpp"

namespace activemap::app::view {

const std::vector<KeyBinding>& key_bindings() {
  static const std::vector<KeyBinding> bindings = {
      {{"space", "p"}, ViewAction::toggle_pause, "pause / run", "pause"},
      {{"n", "."}, ViewAction::step, "one frame (paused)", "step"},
      {{"r"}, ViewAction::reset, "remove the dropped models", "reset"},
      {{"m"}, ViewAction::next_model, "next --model", "model"},
      {{"o"}, ViewAction::cycle_occlusion, "occlusion map / depth / none", "occlusion"},
      {{"w"}, ViewAction::toggle_wireframe, "map wireframe", "wireframe"},
      {{"l"}, ViewAction::toggle_labels, "object labels", "labels"},
      {{"h"}, ViewAction::toggle_hud, "information panel", "hud"},
      {{"s", "f12"}, ViewAction::screenshot, "screenshot (PNG)", "screenshot"},
      {{"escape", "q"}, ViewAction::quit, "quit", "quit"},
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
