#pragma once
// The bench's tables from its run folders, one function for `bench` and `bench-merge`:
// table.csv (one row per run, in the run list's order), table.md (per scene and strategy
// the mean over the seeds, the mean over the scenes per strategy, the margins of object,
// then the Table-1 section of bench_table1.hpp, also alone in table1.md), the per-object
// IoU bars (iou_<scene>.png) and the object-history plots (history_*.png).
// docs/formats.md, "Bench tables".
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"

namespace activemap::app {

// One (scene, strategy, seed) exploration of the bench.
struct BenchRun {
  std::string scene;  // the scene file's stem
  std::filesystem::path file;  // the scene file
  std::string strategy;
  int seed = 1;
  size_t index = 0;            // its place in the full run list (bench_run_list)
  std::filesystem::path dir;  // its run folder (run.json, metrics.json, log.txt)
  bool finished = false;      // its worker was waited for (exited, or killed by a signal)
  int status = -1;            // the worker's exit status; -1: none (not run, killed)
  double child_s = 0.0;       // the worker's wall time, s
  double cpu_s = 0.0;         // the worker's user + system CPU time, s
};

// The run folder's name: <scene>_<strategy>_s<seed>.
std::string bench_run_name(const BenchRun& r);

// The bench's full run list, in its one order: scene files (as given) x strategies x seeds
// 1..N; each run's dir is `runs/<name>` (relative: the caller puts it under its folder).
std::vector<BenchRun> bench_run_list(const std::vector<std::filesystem::path>& scene_files,
                                     const std::vector<std::string>& strategies, int seeds);

// Reads every run's results from its folder (a run with status != 0 is a failed row) and
// writes table.csv, table.md and the IoU bars into `out`. `o` gives the header's seeds,
// steps and leads; `footer` ends table.md (how the runs were made). Returns table.md.
std::string write_bench_tables(const std::filesystem::path& out, const std::vector<BenchRun>& runs,
                               size_t n_scenes, const std::vector<std::string>& strategies, const BenchOptions& o,
                               const std::string& footer);

}  // namespace activemap::app
