// activemap explore: the closed exploration loop on a simulated desk (explore_session.hpp)
// and its run folder: map.json, map.glb, overlay.png, metrics.json, metrics.md,
// trajectory.tum, views.json, report.md (top_view.png, entropy.png), run.json.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>

#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/nbv/strategy.hpp"
#include "commands.hpp"
#include "explore_outputs.hpp"
#include "explore_session.hpp"
#include "map_session.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"

namespace activemap::app {

int run_explore(const ExploreOptions& o) {
  const auto t0 = Clock::now();
  const auto& names = slam::nbv::strategy_names();
  if (std::find(names.begin(), names.end(), o.strategy) == names.end()) {
    std::fprintf(stderr, "activemap explore: unknown strategy '%s' (known: init, random, coverage, object)\n",
                 o.strategy.c_str());
    return kExitBadInput;
  }
  if (o.steps < 0 || o.frame_spacing_m <= 0.0 || !(o.travel_scale_m >= 0.0)) {
    std::fprintf(stderr, "activemap explore: --steps must be >= 0, --frame-spacing > 0 and --travel-scale >= 0\n");
    return kExitBadInput;
  }
  const auto scene = load_scene_for_command(o.scene);
  if (!scene) return kExitBadInput;
  ExploreConfig cfg;
  cfg.strategy = o.strategy;
  cfg.seed = o.seed.value_or(1);
  cfg.noise_seed = o.seed;
  cfg.steps = o.steps;
  cfg.noise = !o.no_noise;
  cfg.frame_spacing_m = o.frame_spacing_m;
  cfg.frame_turn_rad = 2.0 * o.frame_spacing_m;  // rad per m of spacing: 4 deg at 3.5 cm
  cfg.occlusion_penalty = o.occlusion_penalty;
  cfg.travel_scale_m = o.travel_scale_m;
  cfg.follow_leads = o.leads;
  ExploreResult r;
  try {
    r = run_exploration(*scene, cfg);
  } catch (const render::RenderError& e) {
    std::fprintf(stderr, "activemap explore: the renderer failed: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap explore: %s\n", e.what());
    return kExitFailure;
  }
  if (r.mapped_frames == 0) {
    std::fprintf(stderr, "activemap explore: no frame could be mapped (no reachable view, or no table plane)\n");
    return kExitFailure;
  }
  const double loop_s = seconds_since(t0);
  const std::string title = "Exploration of " + scene->file.filename().string() + " (" + o.strategy + ", seed " +
                            std::to_string(cfg.seed) + ", tracked poses)";
  const auto metrics = write_map_results(o.out, r.map, r.last_frame, r.last_pose, &*scene, title);
  slam::io::write_file_atomic(o.out / "trajectory.tum", hw::replay::tum_trajectory_text(r.tracked));
  slam::io::write_file_atomic(o.out / "views.json", views_json(r, o.strategy));
  write_top_view_png(o.out / "top_view.png", *scene, r, title);
  write_entropy_png(o.out / "entropy.png", r, o.strategy);
  const double wall_s = seconds_since(t0);
  slam::io::write_file_atomic(o.out / "report.md", explore_report_markdown(*scene, r, o.strategy, *metrics, wall_s));
  const int nbv_steps = static_cast<int>(
      std::count_if(r.views.begin(), r.views.end(), [](const ExploreView& v) { return v.step > 0; }));
  RunInfo info;
  info.command = "explore";
  info.seed = std::to_string(cfg.seed);
  info.wall_s = wall_s;
  info.timings_s = r.timings_s;
  info.timings_s.push_back({"loop", loop_s});
  info.results = {{"iou3d", metrics->mean_iou3d},
                  {"iou2d", metrics->mean_iou2d},
                  {"cde_cm", metrics->mean_cde_cm},
                  {"yae_deg", metrics->mean_yae_deg},
                  {"missed", metrics->missed},
                  {"false_positives", metrics->false_positives},
                  {"path_m", r.path_m},
                  {"views", static_cast<double>(r.views.size())},
                  {"nbv_steps", static_cast<double>(nbv_steps)},
                  {"frames", static_cast<double>(r.frames)},
                  {"mapped_frames", static_cast<double>(r.mapped_frames)},
                  {"lost_frames", static_cast<double>(r.lost_frames)},
                  {"tracker_restarts", static_cast<double>(r.tracker_restarts)},
                  {"tracked_position_rms_m", r.tracked_position_rms_m},
                  {"wall_s", wall_s}};
  write_run_info(o.out, info);
  std::printf("%s: %zu objects (of %zu true): mean 3D IoU %.3f, 2D IoU %.3f, CDE %.2f cm, YAE %.1f deg, %d missed; "
              "%zu views, path %.2f m, %.1f s\n",
              o.strategy.c_str(), r.map.objects.size(), scene->objects.size(), metrics->mean_iou3d,
              metrics->mean_iou2d, metrics->mean_cde_cm, metrics->mean_yae_deg, metrics->missed, r.views.size(),
              r.path_m, wall_s);
  std::printf("wrote %s/{map.json, map.glb, overlay.png, metrics.json, metrics.md, trajectory.tum, views.json, "
              "report.md, top_view.png, entropy.png, run.json}\n",
              o.out.c_str());
  return kExitOk;
}

}  // namespace activemap::app
