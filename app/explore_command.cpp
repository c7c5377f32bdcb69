// activemap explore: the closed exploration loop (pipeline::ExplorationSession) on the
// simulated rig of a scene (pipeline::sim::SimulatedRig), and its run folder: map.json,
// map.glb, overlay.png, metrics.json, metrics.md, trajectory.tum, views.json, report.md
// (top_view.png, entropy.png), object_history.csv/.png, run.json (with the config that repeats the run).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/pipeline/config_fields.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/pipeline/timing.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "commands.hpp"
#include "explore_outputs.hpp"
#include "map_results.hpp"
#include "map_outputs.hpp"
#include "object_history_outputs.hpp"
#include "run_info.hpp"
#include "scene_exploration.hpp"
#include "scene_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {

// The app's part of explore's config; the session's options nest as "exploration" (found
// by ADL from pipeline::write_fields / read_fields).
template <class V>
void visit_fields(ExploreOptions& o, V& v) {
  v("scene", o.scene);
  v("noise", o.noise);
  v("noise_seed", o.noise_seed);
  v("detector_model", o.detector_model);
  v.nested("exploration", o.exploration);
}

nlohmann::json explore_config_json(const ExploreOptions& o) { return pipeline::write_fields(o); }

Status read_explore_config(const std::filesystem::path& file, ExploreOptions* o) { return pipeline::read_config_file(file.string(), o); }

int run_explore(const ExploreOptions& o) {
  const auto t0 = Clock::now();
  std::string why;
  if (!o.exploration.validate(&why)) {
    std::fprintf(stderr, "activemap explore: %s\n", why.c_str());
    return kExitBadInput;
  }
  if (o.scene.empty()) {
    std::fprintf(stderr, "activemap explore: give --scene FILE (or a --config naming one)\n");
    return kExitBadInput;
  }
  const auto scene = load_scene_for_command(o.scene);
  if (!scene) return kExitBadInput;
  auto explored = explore_scene(*scene, o, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
  if (!explored) {
    std::fprintf(stderr, "activemap explore: %s\n", explored.why().c_str());
    return exit_code(explored.status());
  }
  if (explored->result.mapped_frames == 0) {
    std::fprintf(stderr, "activemap explore: no frame could be mapped (no reachable view, or no table plane)\n");
    return kExitFailure;
  }
  write_explore_run(o.out, *scene, o, *explored, seconds_since(t0));
  return kExitOk;
}

void write_explore_run(const std::filesystem::path& out, const hw::sim::Scene& scene_ref, const ExploreOptions& o,
                       const SceneExploration& explored, double loop_s) {
  const hw::sim::Scene* scene = &scene_ref;
  const auto t0 = Clock::now();
  const pipeline::ExploreResult& r = explored.result;
  const std::string& strategy = o.exploration.strategy;
  const std::string title = "Exploration of " + scene->file.filename().string() + " (" + strategy + ", seed " +
                            std::to_string(o.exploration.seed) + ", tracked poses)";
  const slam::eval::SceneObjectMetrics& metrics = explored.metrics;
  const nlohmann::json history = object_history_json(r.object_history);
  // metrics.json: "degraded" and "degraded_objects" beside the per-object rows ("objects").
  write_map_results(out, r.map, r.last_frame, r.last_pose, &metrics, title,
                    {{"degraded", history["degraded"]}, {"degraded_objects", history["degraded_objects"]}});
  slam::io::write_file_atomic(out / "metrics.md",
                              metrics_markdown(metrics, title) + object_history_markdown(r.object_history));
  write_object_history(out, r.object_history, strategy + ", seed " + std::to_string(o.exploration.seed));
  slam::io::write_file_atomic(out / "trajectory.tum", hw::replay::tum_trajectory_text(r.tracked));
  slam::io::write_file_atomic(out / "views.json", views_json(r, strategy));
  write_top_view_png(out / "top_view.png", *scene, r, title);
  write_entropy_png(out / "entropy.png", r, strategy);
  const double wall_s = loop_s + seconds_since(t0);
  slam::io::write_file_atomic(out / "report.md", explore_report_markdown(*scene, r, strategy, metrics, wall_s));
  const int nbv_steps = static_cast<int>(
      std::count_if(r.views.begin(), r.views.end(), [](const pipeline::ExploreView& v) { return v.step > 0; }));
  RunInfo info;
  info.command = "explore";
  info.seed = std::to_string(o.exploration.seed);
  info.config = explore_config_json(o);
  info.wall_s = wall_s;
  info.timings_s = r.timings_s;
  info.timings_s.push_back({"loop", loop_s});
  info.results = {{"iou3d", metrics.mean_iou3d},
                  {"iou2d", metrics.mean_iou2d},
                  {"cde_cm", metrics.mean_cde_cm},
                  {"yae_deg", metrics.mean_yae_deg},
                  {"missed", metrics.missed},
                  {"false_positives", metrics.false_positives},
                  {"objects", history["objects"].get<double>()},
                  {"degraded", history["degraded"].get<double>()},
                  {"path_m", r.path_m},
                  {"views", static_cast<double>(r.views.size())},
                  {"nbv_steps", static_cast<double>(nbv_steps)},
                  {"frames", static_cast<double>(r.frames)},
                  {"mapped_frames", static_cast<double>(r.mapped_frames)},
                  {"lost_frames", static_cast<double>(r.lost_frames)},
                  {"tracker_restarts", static_cast<double>(r.tracker_restarts)},
                  {"arm_hits", static_cast<double>(r.arm_hits)},
                  {"tracked_position_rms_m", r.tracked_position_rms_m},
                  {"wall_s", wall_s}};
  write_run_info(out, info);
  std::printf("%s: %zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed; "
              "%zu views, path %.2f m, %.1f s\n",
              strategy.c_str(), r.map.objects.size(), scene->objects.size(), metrics.mean_iou3d, metrics.mean_iou2d,
              metrics.mean_cde_cm, metrics.mean_yae_deg, metrics.missed, r.views.size(), r.path_m, wall_s);
  if (r.arm_hits > 0)
    std::printf("note: on %d of its paths the arm touched a true object or the desk that its map did not show "
                "(views.json: arm_hit)\n",
                r.arm_hits);
  std::printf("wrote %s/{map.json, map.glb, overlay.png, metrics.json, metrics.md, trajectory.tum, views.json, "
              "report.md, top_view.png, entropy.png, object_history.csv, object_history.png, run.json}\n",
              shown_path(out).c_str());
}

}  // namespace activemap::app
