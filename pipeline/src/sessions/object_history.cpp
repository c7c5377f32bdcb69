#include "activemap/pipeline/object_history.hpp"

#include <cstdio>
#include <map>

namespace activemap::pipeline {

std::vector<ObjectHistoryRow> object_history_rows(int step, int view, const slam::eval::SceneObjectMetrics& metrics,
                                                  const slam::ObjectMap& map) {
  std::map<std::string, int> observations;  // estimate name (map_solids' "<class>_<id>") -> observations
  for (const auto& o : map.objects) observations[o.class_name + "_" + std::to_string(o.id)] = o.observations;
  std::vector<ObjectHistoryRow> rows;
  rows.reserve(metrics.rows.size());
  for (const auto& m : metrics.rows) {
    ObjectHistoryRow r;
    r.step = step;
    r.view = view;
    r.object = m.name;
    r.class_name = m.class_name;
    if (m.matched) {
      const auto it = observations.find(m.estimated_name);
      r.keyframes = it == observations.end() ? 0 : it->second;
      r.iou3d = m.iou3d;
      r.iou2d = m.iou2d;
    }
    rows.push_back(r);
  }
  return rows;
}

std::vector<ObjectTrend> object_trends(const std::vector<ObjectHistoryRow>& rows, double margin) {
  std::vector<ObjectTrend> out;
  std::map<std::string, size_t> index;
  for (const auto& r : rows) {
    auto [it, fresh] = index.try_emplace(r.object, out.size());
    if (fresh) {
      ObjectTrend t;
      t.object = r.object;
      t.class_name = r.class_name;
      t.best_iou3d = r.iou3d;
      t.best_view = r.view;
      out.push_back(t);
    }
    ObjectTrend& t = out[it->second];
    if (r.iou3d > t.best_iou3d) {
      t.best_iou3d = r.iou3d;
      t.best_view = r.view;
    }
    t.final_iou3d = r.iou3d;
    t.final_keyframes = r.keyframes;
  }
  for (auto& t : out) t.degraded = t.final_iou3d < t.best_iou3d - margin;
  return out;
}

std::vector<ObjectTrend> degraded_objects(const std::vector<ObjectHistoryRow>& rows, double margin) {
  std::vector<ObjectTrend> out;
  for (auto& t : object_trends(rows, margin))
    if (t.degraded) out.push_back(std::move(t));
  return out;
}

std::string object_history_csv(const std::vector<ObjectHistoryRow>& rows) {
  std::string s = "step,view,object,class,keyframes,iou3d,iou2d\n";
  char buf[256];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%d,%s,%s,%d,%.4f,%.4f\n", r.step, r.view, r.object.c_str(),
                  r.class_name.c_str(), r.keyframes, r.iou3d, r.iou2d);
    s += buf;
  }
  return s;
}

}  // namespace activemap::pipeline
