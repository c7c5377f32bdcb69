#include "event_script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "view_keys.hpp"

namespace activemap::app::view {

namespace {

bool read_number(std::istringstream& in, double* x) {
  std::string t;
  if (!(in >> t)) return false;
  try {
    size_t used = 0;
    *x = std::stod(t, &used);
    return used == t.size() && std::isfinite(*x);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

Result<std::vector<ScriptEvent>> parse_event_script(const std::string& text, const std::string& name) {
  std::vector<ScriptEvent> out;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream in(line);
    std::string when;
    if (!(in >> when)) continue;  // blank or comment
    const std::string where = name + ":" + std::to_string(number) + ": ";
    ScriptEvent e;
    e.line = number;
    double t = 0.0;
    if (when == "frame") {
      if (!read_number(in, &t) || t < 0.0 || t != std::floor(t) || t > 1e9)
        return Status::bad_input(where + "\"frame\" needs a frame number >= 0");
      e.at_frame = static_cast<long>(t);
    } else if (when == "at") {
      if (!read_number(in, &t) || t < 0.0) return Status::bad_input(where + "\"at\" needs seconds >= 0");
      e.at_s = t;
    } else {
      return Status::bad_input(where + "a line starts with \"frame N\" or \"at SECONDS\", not \"" + when + "\"");
    }
    std::string action;
    if (!(in >> action)) return Status::bad_input(where + "no action (click, right-click, key or quit)");
    if (action == "click" || action == "right-click") {
      e.kind = action == "click" ? ScriptEvent::Kind::click : ScriptEvent::Kind::right_click;
      if (!read_number(in, &e.u) || !read_number(in, &e.v))
        return Status::bad_input(where + action + " needs the image pixel \"u v\"");
    } else if (action == "key") {
      e.kind = ScriptEvent::Kind::key;
      if (!(in >> e.key)) return Status::bad_input(where + "key needs a key name");
      if (!action_for_key(e.key))
        return Status::bad_input(where + "unknown key \"" + e.key + "\" (keys: " + key_names() + ")");
    } else if (action == "quit") {
      e.kind = ScriptEvent::Kind::quit;
    } else {
      return Status::bad_input(where + "unknown action \"" + action + "\" (click, right-click, key or quit)");
    }
    std::string extra;
    if (in >> extra) return Status::bad_input(where + "unexpected \"" + extra + "\" after the event");
    out.push_back(e);
  }
  return out;
}

Result<std::vector<ScriptEvent>> read_event_script(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return Status::bad_input(file.string() + ": cannot read the event script");
  std::stringstream text;
  text << in.rdbuf();
  return parse_event_script(text.str(), file.string());
}

std::vector<ScriptEvent> EventQueue::due(long frame, double elapsed_s) {
  std::vector<ScriptEvent> out;
  while (next_ < events_.size()) {
    const ScriptEvent& e = events_[next_];
    const bool now = e.at_frame ? *e.at_frame <= frame : *e.at_s <= elapsed_s;
    if (!now) break;
    out.push_back(e);
    ++next_;
  }
  return out;
}

}  // namespace activemap::app::view
