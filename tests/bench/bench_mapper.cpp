// The object mapper's cost per keyframe (issue 15): slam::ObjectMapper::add_keyframe alone,
// one thread, on rendered frames with true camera poses (the frames, their line segments and
// the table plane are prepared before the clock starts).
//   BM_MapperPerKeyframe/cabinet         assets/scenes/cabinet.yaml, the ring path (24 frames
//                                        around a 0.80 x 0.45 x 0.55 m cabinet from 2.0 m),
//                                        every 2nd frame mapped: 12 keyframes
//   BM_MapperPerKeyframe/cabinet_no_cap  the same without the points budget (max_object_points 0)
//   BM_MapperPerKeyframe/cabinet_budget_N  with a budget of N points (the default: 8000)
//   BM_MapperPerKeyframe/sceneN          a paper desk scene, the four init views (as `activemap
//                                        map --views init`)
//   BM_MapperPerKeyframe/household/NAME  a household scene (assets/scenes/household), the same
//   BM_MapperPerKeyframe/..._ring        the same scene along the ring path, 16 views all around
//                                        its objects, every one mapped (issue 18: an exploration
//                                        maps each object in many keyframes, not only four)
// One iteration maps the whole sequence with a fresh mapper. Counters: ms_per_kf_median (the
// median over every keyframe of every iteration; cpu_ms_per_kf_median: the thread's CPU time, which
// a machine loaded by other work inflates less), ms_per_kf_max, the stages' medians (ms, wall:
// association, isolation forest, initial pose, optimisation, merge), keyframes, object_points
// (the most points an object held), iou3d (mean over the true objects of the best 3D IoU of
// a mapped object of their class).
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/sim/ground_truth.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/pipeline/default_assets.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/slam/eval/iou_solid.hpp"
#include "activemap/slam/frames/line_extractor.hpp"
#include "activemap/slam/mapping/object_mapper.hpp"

using namespace activemap;

namespace {
struct Keyframe {
  slam::RgbdFrame frame;
  slam::Isometry3 T_world_camera;
  std::vector<slam::LineSegment2> lines;
};

struct Sequence {
  hw::sim::Scene scene;
  slam::TablePlane table;
  std::vector<Keyframe> keyframes;
};

// The keyframes of a scene along a path, every `map_every` frames (noise on, the scene's seeds).
const Sequence& sequence(const std::string& scene_file, const std::string& path, int frames,
                         int map_every) {
  static std::map<std::string, Sequence> cache;
  const std::string key = scene_file + "|" + path;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  Sequence s;
  s.scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / scene_file);
  hw::replay::SimSequenceOptions o;
  o.path = path;
  o.frames = frames;
  o.prior = false;  // the scene's own sensor and detector seeds, as `activemap map`
  hw::replay::SimSequence seq(s.scene, o);
  for (size_t i = 0; i < seq.frames(); ++i) {
    if (i % static_cast<size_t>(map_every) != 0) {
      seq.skip();
      continue;
    }
    hw::FrameRead r = seq.next();
    Keyframe k;
    k.frame = r.frame;
    k.T_world_camera = seq.path()[i];
    cv::Mat gray;
    cv::cvtColor(k.frame.bgr, gray, cv::COLOR_BGR2GRAY);
    k.lines = slam::extract_lines(gray);
    s.keyframes.push_back(std::move(k));
  }
  for (const auto& k : s.keyframes)
    if (auto plane =
            pipeline::table_from_frame(k.frame, k.T_world_camera, Eigen::Vector3d::UnitZ(), 30.0)) {
      s.table = *plane;
      break;
    }
  return cache.emplace(key, std::move(s)).first->second;
}

double mean_best_iou(const hw::sim::Scene& scene,
                     const std::vector<slam::eval::ObjectSolid>& mapped) {
  const auto truth = hw::sim::truth_solids(scene);
  if (truth.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& t : truth) {
    double best = 0.0;
    for (const auto& m : mapped)
      if (m.class_name == t.class_name) best = std::max(best, slam::eval::iou_3d(t, m));
    sum += best;
  }
  return sum / static_cast<double>(truth.size());
}

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_MapperPerKeyframe(benchmark::State& state, std::string scene_file, std::string path,
                          int frames, int map_every, int max_object_points) {
  cv::setNumThreads(1);
  const Sequence& seq = sequence(scene_file, path, frames, map_every);
  auto shapes = pipeline::default_shape_table();
  if (!shapes) {
    state.SkipWithError(shapes.why().c_str());
    return;
  }
  slam::ObjectMapperOptions mo;
  if (max_object_points >= 0) mo.max_object_points = max_object_points;
  std::vector<double> ms, cpu_ms, association, isolation, initial, optimise, merge;
  int most_points = 0;
  double iou = 0.0;
  for (auto _ : state) {
    slam::ObjectMapper mapper(*shapes, mo);
    mapper.set_table_plane(seq.table);
    for (const Keyframe& k : seq.keyframes) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = thread_cpu_ms();
      const slam::MapperFrameReport rep = mapper.add_keyframe(k.frame, k.T_world_camera, k.lines);
      cpu_ms.push_back(thread_cpu_ms() - c0);
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      association.push_back(rep.association_ms);
      isolation.push_back(rep.isolation_ms);
      initial.push_back(rep.initial_pose_ms);
      optimise.push_back(rep.optimise_ms);
      merge.push_back(rep.merge_ms);
      most_points = std::max(most_points, rep.object_points);
    }
    state.PauseTiming();
    iou = mean_best_iou(seq.scene, mapper.solids());
    state.ResumeTiming();
  }
  state.counters["ms_per_kf_median"] = median(ms);
  state.counters["ms_per_kf_max"] = ms.empty() ? 0.0 : *std::max_element(ms.begin(), ms.end());
  state.counters["cpu_ms_per_kf_median"] = median(cpu_ms);
  state.counters["association_ms"] = median(association);
  state.counters["isolation_ms"] = median(isolation);
  state.counters["initial_pose_ms"] = median(initial);
  state.counters["optimise_ms"] = median(optimise);
  state.counters["merge_ms"] = median(merge);
  state.counters["keyframes"] = static_cast<double>(seq.keyframes.size());
  state.counters["object_points"] = most_points;
  state.counters["iou3d"] = iou;
  state.SetLabel(
      scene_file + ", " + path + " path, every " + std::to_string(map_every) + ". frame, " +
      (max_object_points == 0 ? "no points budget"
                              : "budget " + std::to_string(mo.max_object_points) + " points"));
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_MapperPerKeyframe/cabinet", BM_MapperPerKeyframe,
                               "assets/scenes/cabinet.yaml", "ring", 24, 2, -1)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(3);
  benchmark::RegisterBenchmark("BM_MapperPerKeyframe/cabinet_no_cap", BM_MapperPerKeyframe,
                               "assets/scenes/cabinet.yaml", "ring", 24, 2, 0)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  for (int budget : {4000, 16000})
    benchmark::RegisterBenchmark(
        ("BM_MapperPerKeyframe/cabinet_budget_" + std::to_string(budget)).c_str(),
        BM_MapperPerKeyframe, "assets/scenes/cabinet.yaml", "ring", 24, 2, budget)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  // Issue 18: every paper and household scene, the init views and a ring of 16 views (an
  // exploration's many keyframes per object: each object seen from all around).
  std::vector<std::pair<std::string, std::string>> scenes;  // name, file
  for (int n = 1; n <= 7; ++n)
    scenes.emplace_back("scene" + std::to_string(n), "assets/scenes/paper/scene" + std::to_string(n) + ".yaml");
  for (const char* h : {"breakfast", "coffee_break", "kids_corner", "lunch_clutter", "pantry_shelf_edge",
                        "side_edges", "tall_hides_small"})
    scenes.emplace_back(std::string("household/") + h, std::string("assets/scenes/household/") + h + ".yaml");
  for (const auto& [name, file] : scenes) {
    benchmark::RegisterBenchmark(("BM_MapperPerKeyframe/" + name).c_str(), BM_MapperPerKeyframe, file, "init", 61,
                                 20, -1)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark(("BM_MapperPerKeyframe/" + name + "_ring").c_str(), BM_MapperPerKeyframe, file,
                                 "ring", 16, 1, -1)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
