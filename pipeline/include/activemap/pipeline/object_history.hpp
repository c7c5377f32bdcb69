#pragma once
// pipeline::ObjectHistoryRow: how each true object's estimate grew during an exploration
// (issue 17, item 3). After every view frame is mapped, the session's Evaluation scores the
// map (the same matching as the final metrics: same class, Hungarian, the evaluation's
// gate) and each true object gets a row: the keyframes that have observed its matched
// estimate so far (MapObject::observations; 0 when missed) and its 3D and 2D IoU (0 when
// missed). An object is *degraded* when its final 3D IoU is more than 0.05 below its best
// over the run.
#include <string>
#include <vector>

#include "activemap/slam/eval/object_metrics.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::pipeline {

struct ObjectHistoryRow {
  int step = 0;           // 0: init views; 1..steps: NBV steps
  int view = 0;           // index of the view in ExploreResult::views
  std::string object;     // the true object's name
  std::string class_name;
  int keyframes = 0;      // frames that observed its matched estimate so far (0: missed)
  double iou3d = 0.0;     // [0, 1]; 0 when missed
  double iou2d = 0.0;
};

// The rows of one view: one per true object of `metrics`, in its order; `map` is the map
// that was scored (its estimates named "<class>_<id>", slam/eval/map_solids.hpp).
std::vector<ObjectHistoryRow> object_history_rows(int step, int view, const slam::eval::SceneObjectMetrics& metrics,
                                                  const slam::ObjectMap& map);

inline constexpr double kDegradedMargin = 0.05;  // of 3D IoU

struct ObjectTrend {
  std::string object, class_name;
  double best_iou3d = 0.0;   // the best 3D IoU over the run
  int best_view = 0;         // the first view where it was reached
  double final_iou3d = 0.0;  // at the object's last row
  int final_keyframes = 0;
  bool degraded = false;     // final_iou3d < best_iou3d - margin
};

// Per true object (in the order of first appearance), its best and final 3D IoU.
std::vector<ObjectTrend> object_trends(const std::vector<ObjectHistoryRow>& rows,
                                       double margin = kDegradedMargin);

// The degraded ones among object_trends(rows, margin).
std::vector<ObjectTrend> degraded_objects(const std::vector<ObjectHistoryRow>& rows,
                                          double margin = kDegradedMargin);

// "object_history.csv" (docs/formats.md): step,view,object,class,keyframes,iou3d,iou2d.
std::string object_history_csv(const std::vector<ObjectHistoryRow>& rows);

}  // namespace activemap::pipeline
