#include "hud_layout.hpp"

#include <algorithm>
#include <cstdio>

#include "bitmap_font.hpp"
#include "view_keys.hpp"

namespace activemap::app::view {

namespace {
std::string format(const char* fmt, auto... args) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}
}  // namespace

std::vector<std::string> hud_panel_lines(const HudStats& s) {
  std::vector<std::string> lines;
  std::string frame = "frame " + std::to_string(s.frame_index);
  if (s.frames) frame += "/" + std::to_string(*s.frames);
  if (s.loop > 1) frame += " (loop " + std::to_string(s.loop) + ")";
  lines.push_back(s.source + "  " + frame + (s.paused ? "  PAUSED" : ""));
  lines.push_back(format("%.1f fps  camera %s  track %s  map %s  physics %.1f  composite %.1f  hud %.1f ms", s.fps,
                         s.cached ? "-" : format("%.1f", s.camera_ms).c_str(),
                         s.cached ? "-" : format("%.1f", s.track_ms).c_str(),
                         s.cached ? "-" : format("%.1f", s.map_ms).c_str(), s.physics_ms, s.composite_ms, s.hud_ms));
  lines.push_back("pose " + (s.pose_state.empty() ? std::string("none") : s.pose_state) + "  occlusion " + s.occlusion +
                  "  map objects " + std::to_string(s.map_objects) + "  bodies " + std::to_string(s.bodies));
  lines.push_back(format("model %d/%d %s", s.model_number, s.models, s.model.c_str()));
  if (!s.message.empty()) lines.push_back(s.message);
  return lines;
}

std::string hud_help_line() {
  std::string out = "click drop  right-click push";
  for (const KeyBinding& b : key_bindings()) {
    std::string keys;
    for (const std::string& k : b.keys) keys += (keys.empty() ? "" : "/") + (k == "escape" ? std::string("esc") : k);
    out += "  " + keys + " " + b.hint;
  }
  return out;
}

std::string object_label_text(const slam::MapObject& o) {
  const Eigen::Vector3d size_cm = 200.0 * o.half_extents;
  return format("%s %.1fx%.1fx%.1f cm", o.class_name.empty() ? "object" : o.class_name.c_str(), size_cm.x(),
                size_cm.y(), size_cm.z());
}

std::vector<LabelAnchor> label_anchors(const slam::ObjectMap& map, const slam::PinholeCamera& K,
                                       const slam::Isometry3& T_world_camera, const Letterbox& box) {
  std::vector<LabelAnchor> out;
  const slam::Isometry3 T_camera_world = T_world_camera.inverse();
  for (const slam::MapObject& o : map.objects) {
    if (!slam::valid_object(o)) continue;
    const slam::Isometry3 T = o.T_world_object();
    const Eigen::Vector3d top = T * Eigen::Vector3d(0.0, 0.0, o.half_extents.z());
    const auto uv = K.project(T_camera_world * top);
    if (!uv || !K.inside(*uv)) continue;
    const Eigen::Vector2d w = image_to_window(box, K.width, K.height, *uv);
    out.push_back({o.id, cv::Point(static_cast<int>(std::lround(w.x())), static_cast<int>(std::lround(w.y()))),
                   object_label_text(o)});
  }
  return out;
}

std::vector<HudBox> layout_hud(const std::vector<std::string>& panel_lines, const std::string& help_line,
                               const std::vector<LabelAnchor>& labels, cv::Size window,
                               const HudLayoutOptions& opt) {
  std::vector<HudBox> boxes;
  const int pad = opt.padding;
  const cv::Rect screen(0, 0, window.width, window.height);
  auto text_box = [&](HudBox::Kind kind, const std::vector<std::string>& lines, cv::Point top_left) {
    HudBox b;
    b.kind = kind;
    int w = 0;
    for (const std::string& l : lines) w = std::max(w, text_width(l));
    b.rect = cv::Rect(top_left.x, top_left.y, w + 2 * pad, static_cast<int>(lines.size()) * kGlyphHeight + 2 * pad);
    for (size_t i = 0; i < lines.size(); ++i)
      b.texts.push_back({cv::Point(top_left.x + pad, top_left.y + pad + static_cast<int>(i) * kGlyphHeight), lines[i]});
    return b;
  };
  if (opt.panel && !panel_lines.empty()) {
    HudBox p = text_box(HudBox::Kind::panel, panel_lines, {0, 0});
    p.rect &= screen;
    boxes.push_back(p);
  }
  if (opt.help && !help_line.empty()) {
    // Wrapped at its double spaces to the window's width (a part longer than that is cut).
    std::vector<std::string> lines{""};
    const int max_chars = std::max(1, (window.width - 2 * pad) / kGlyphWidth);
    for (size_t at = 0; at < help_line.size();) {
      const size_t next = help_line.find("  ", at);
      const std::string part = help_line.substr(at, next == std::string::npos ? std::string::npos : next - at);
      at = next == std::string::npos ? help_line.size() : next + 2;
      std::string& line = lines.back();
      if (!line.empty() && static_cast<int>(line.size() + 2 + part.size()) > max_chars) lines.push_back("");
      lines.back() += (lines.back().empty() ? "" : "  ") + part;
      if (static_cast<int>(lines.back().size()) > max_chars) lines.back().resize(static_cast<size_t>(max_chars));
    }
    HudBox h = text_box(HudBox::Kind::help, lines,
                        {0, window.height - static_cast<int>(lines.size()) * kGlyphHeight - 2 * pad});
    h.rect &= screen;
    boxes.push_back(h);
  }
  if (!opt.labels) return boxes;
  for (const LabelAnchor& a : labels) {
    const int w = text_width(a.text) + 2 * pad, h = kGlyphHeight + 2 * pad;
    cv::Point tl(std::clamp(a.window_px.x - w / 2, 0, std::max(0, window.width - w)),
                 std::clamp(a.window_px.y - h - 4, 0, std::max(0, window.height - h)));
    bool placed = false;
    for (int tries = 0; tries < 8 && !placed; ++tries) {
      const cv::Rect r(tl.x, tl.y, w, h);
      const bool overlaps = std::any_of(boxes.begin(), boxes.end(), [&](const HudBox& b) {
        return (b.rect & r).area() > 0;
      });
      if (!overlaps && (r & screen) == r) {
        HudBox b = text_box(HudBox::Kind::label, {a.text}, tl);
        b.texts.front().colour = cv::Vec3b(120, 255, 255);  // light yellow
        b.anchor = a.window_px;
        b.object_id = a.object_id;
        boxes.push_back(b);
        placed = true;
      } else {
        tl.y += h + 1;  // below the box it hit
      }
    }
  }
  return boxes;
}

}  // namespace activemap::app::view
