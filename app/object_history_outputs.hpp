#pragma once
// explore's files of the object history (pipeline/object_history.hpp; docs/explore.md):
// object_history.csv, object_history.png (3D IoU against the keyframes that observed each
// true object, one line per object), the degraded objects for metrics.json and metrics.md.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "activemap/pipeline/object_history.hpp"

namespace activemap::app {

// object_history.csv and object_history.png in `out`.
void write_object_history(const std::filesystem::path& out, const std::vector<pipeline::ObjectHistoryRow>& rows,
                          const std::string& title);
// One line per true object: (keyframes, 3D IoU) at each view.
void write_object_history_png(const std::filesystem::path& file, const std::vector<pipeline::ObjectHistoryRow>& rows,
                              const std::string& title);
// {"objects": N, "degraded": K, "degraded_objects": [{name, class, best_iou3d, best_view, final_iou3d}]}.
nlohmann::json object_history_json(const std::vector<pipeline::ObjectHistoryRow>& rows);
// metrics.md's section: per true object its best 3D IoU (view), final, keyframes, degraded.
std::string object_history_markdown(const std::vector<pipeline::ObjectHistoryRow>& rows);

}  // namespace activemap::app
