#pragma once
// `activemap view --events FILE`: a script of clicks and keys for the viewer (tests,
// recorded demos). One event a line, '#' starts a comment:
//
//   frame 30 click 320 250        left click at image pixel (u, v) in the viewer's 30th frame
//   frame 40 right-click 300 240  right click (push the nearest virtual body)
//   at 2.5 key space              a key 2.5 s (wall clock) after the window opened
//   frame 90 key s                key names as in docs/ar.md's table (view_keys.hpp)
//   frame 120 quit                close the viewer
//
// "frame N" counts the frames the viewer has drawn (0 = the first), paused or not, so a
// script is the same on a fast and a slow machine; "at T" is seconds since the window
// opened. Pixels are the camera image's (u right, v down, (0, 0) the first pixel's centre),
// whatever the window's size.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/status.hpp"

namespace activemap::app::view {

struct ScriptEvent {
  enum class Kind { click, right_click, key, quit };
  Kind kind = Kind::key;
  std::optional<long> at_frame;  // exactly one of at_frame / at_s is set
  std::optional<double> at_s;
  double u = 0.0, v = 0.0;  // image pixel (click, right_click)
  std::string key;          // key name (key)
  int line = 0;             // in the script, for messages
};

// Parses a script's text; `name` (the file) prefixes errors: "FILE:LINE: ...". Events come
// out in the script's order.
Result<std::vector<ScriptEvent>> parse_event_script(const std::string& text, const std::string& name);
Result<std::vector<ScriptEvent>> read_event_script(const std::filesystem::path& file);

// Hands out the events as they fall due (in script order: a later line waits for the
// earlier ones).
class EventQueue {
 public:
  explicit EventQueue(std::vector<ScriptEvent> events) : events_(std::move(events)) {}
  // The events due at drawn frame `frame`, `elapsed_s` after the window opened.
  std::vector<ScriptEvent> due(long frame, double elapsed_s);
  bool empty() const { return next_ >= events_.size(); }

 private:
  std::vector<ScriptEvent> events_;
  size_t next_ = 0;
};

}  // namespace activemap::app::view
