#include "object_history_outputs.hpp"

#include <cstdio>
#include <map>

#include "activemap/slam/io/atomic_file.hpp"
#include "line_plot.hpp"

namespace activemap::app {

void write_object_history(const std::filesystem::path& out, const std::vector<pipeline::ObjectHistoryRow>& rows,
                          const std::string& title) {
  slam::io::write_file_atomic(out / "object_history.csv", pipeline::object_history_csv(rows));
  write_object_history_png(out / "object_history.png", rows, title);
}

void write_object_history_png(const std::filesystem::path& file, const std::vector<pipeline::ObjectHistoryRow>& rows,
                              const std::string& title) {
  std::vector<PlotSeries> series;
  std::map<std::string, size_t> index;
  for (const auto& r : rows) {
    auto [it, fresh] = index.try_emplace(r.object, series.size());
    if (fresh) series.push_back({r.object, {}});
    series[it->second].points.emplace_back(r.keyframes, r.iou3d);
  }
  write_line_plot_png(file, series, "keyframes that observed the object (at each view)", "3D IoU",
                      title + ": 3D IoU per object");
}

nlohmann::json object_history_json(const std::vector<pipeline::ObjectHistoryRow>& rows) {
  const auto trends = pipeline::object_trends(rows);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& t : trends)
    if (t.degraded)
      list.push_back({{"name", t.object},
                      {"class", t.class_name},
                      {"best_iou3d", t.best_iou3d},
                      {"best_view", t.best_view},
                      {"final_iou3d", t.final_iou3d}});
  return {{"objects", trends.size()}, {"degraded", list.size()}, {"degraded_objects", list}};
}

std::string object_history_markdown(const std::vector<pipeline::ObjectHistoryRow>& rows) {
  const auto trends = pipeline::object_trends(rows);
  int degraded = 0;
  for (const auto& t : trends) degraded += t.degraded;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "\n## During the run\n\n%d of %zu objects degraded (final 3D IoU more than %.2f below the best after "
                "any view; object_history.csv, object_history.png).\n\n",
                degraded, trends.size(), pipeline::kDegradedMargin);
  std::string s = buf;
  s += "| object | best 3D IoU | at view | final 3D IoU | keyframes | degraded |\n|---|---|---|---|---|---|\n";
  for (const auto& t : trends) {
    std::snprintf(buf, sizeof buf, "| %s | %.3f | %d | %.3f | %d | %s |\n", t.object.c_str(), t.best_iou3d,
                  t.best_view, t.final_iou3d, t.final_keyframes, t.degraded ? "yes" : "no");
    s += buf;
  }
  return s;
}

}  // namespace activemap::app
