#pragma once
// The bench's Table-1 section (issue 17, item 5), written into table.md and alone into
// table1.md by write_bench_tables: for the run's scene set, one row per strategy (3D IoU,
// 2D IoU, CDE, YAE, path, views, degraded fraction; the mean over its scene x seed runs,
// the paper's Table-1 layout), the paired statistics over the scene x seed runs
// (slam/eval/paired_difference.hpp), the degraded objects (pipeline/object_history.hpp),
// and the object-history plots: history_<scene>.png (the object strategy's seed, else the
// last strategy's: 3D IoU against keyframes, one line per object) and history_summary.png
// (per strategy, the mean 3D IoU of all objects at each keyframe count).
#include <filesystem>
#include <string>
#include <vector>

#include "activemap/pipeline/object_history.hpp"

namespace activemap::app {

struct Table1Run {
  std::string scene, strategy;
  int seed = 1;
  bool ok = false;
  double iou3d = 0, iou2d = 0, cde_cm = 0, yae_deg = 0, path_m = 0, views = 0;
  int objects = 0, degraded = 0;  // true objects; those degraded (run.json results)
  struct Degraded {
    std::string object;
    double best_iou3d = 0, final_iou3d = 0;
    int best_view = 0;
  };
  std::vector<Degraded> degraded_objects;             // metrics.json "degraded_objects"
  std::vector<pipeline::ObjectHistoryRow> history;    // object_history.csv
};

// Fills degraded_objects and history from a run folder's metrics.json and object_history.csv
// (left empty where a file is missing or unreadable: a run of an older build).
void read_table1_extras(const std::filesystem::path& dir, Table1Run* run);

// The scene set's name: the scenes folder's name (a file's parent folder's).
std::string bench_set_name(const std::filesystem::path& scenes);

// The section's markdown ("## Table 1: <set>" ...), its plots written into `out`.
std::string write_bench_table1(const std::filesystem::path& out, const std::string& set,
                               const std::vector<Table1Run>& runs, const std::vector<std::string>& strategies);

}  // namespace activemap::app
