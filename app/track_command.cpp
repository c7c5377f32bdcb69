// activemap track: camera tracking on a TUM RGB-D folder or on the simulator along a
// scripted path; writes the trajectory, keyframes, point map and (with truth) the errors.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "commands.hpp"
#include "run_info.hpp"
#include "tum_input.hpp"
#include "track_outputs.hpp"

namespace activemap::app {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

FrameLog log_line(const slam::RgbdFrame& f, const slam::tracking::TrackResult& r) {
  return {f.timestamp, f.index, slam::tracking::state_name(r.state), r.features, r.matches, r.inliers,
          r.keyframe, r.track_ms, r.ba_ms, r.note, r.track_cpu_ms};
}
}  // namespace

int run_track(const TrackOptions& o) {
  const auto t0 = Clock::now();
  slam::tracking::TrackerOptions topt;
  topt.local_ba = !o.no_ba;
  topt.use_prior = !o.no_prior;
  if (o.seed) topt.seed = *o.seed;
  slam::tracking::Tracker tracker(topt);
  std::vector<FrameLog> log;
  std::vector<slam::eval::StampedPose> truth;
  std::string source;
  bool same_world_frame = false;
  std::vector<double> frame_times;

  if (!o.tum.empty()) {
    auto reader = open_tum_for_command("track", o.tum, o.intrinsics, o.stride, o.max_frames);
    if (!reader) return kExitBadInput;
    spdlog::info("TUM folder {}: {} frames (stride {}), intrinsics {}, {} ground-truth poses", o.tum.string(),
                 reader->size(), o.stride, reader->intrinsics().name, reader->groundtruth().size());
    source = "tum:" + o.tum.string() + (o.stride > 1 ? " stride " + std::to_string(o.stride) : "");
    truth = reader->groundtruth();
    for (size_t i = 0; i < reader->size(); ++i) {
      std::string why;
      auto frame = reader->read(i, &why);
      if (!frame) {
        spdlog::warn("frame {}: skipped: {}", i, why);
        continue;
      }
      const auto r = tracker.track(*frame);
      log.push_back(log_line(*frame, r));
      spdlog::debug("frame {}: {} ({} inliers, {:.1f} ms)", i, log.back().state, r.inliers, r.track_ms);
    }
  } else {
    const hw::sim::SceneLoadResult loaded = hw::sim::load_scene(o.scene);
    if (!loaded.scene) {
      for (const auto& e : loaded.errors) std::fprintf(stderr, "error: %s\n", e.str().c_str());
      return kExitBadInput;
    }
    hw::replay::SimSequenceOptions so;
    so.path = o.path;
    so.frames = o.frames;
    so.noise = !o.no_noise;
    so.prior = true;  // the first frame is anchored on the prior even with --no-prior
    so.seed = o.seed;
    std::unique_ptr<hw::replay::SimSequence> seq;
    try {
      seq = std::make_unique<hw::replay::SimSequence>(*loaded.scene, so);
    } catch (const render::RenderError& e) {
      std::fprintf(stderr, "activemap track: the renderer failed: %s\n", e.what());
      return kExitFailure;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "activemap track: %s\n", e.what());
      return kExitBadInput;
    }
    spdlog::info("simulator: {} path, {} frames, noise {}, prior {}", o.path, seq->size(), o.no_noise ? "off" : "on",
                 o.no_prior ? "first frame only" : "on");
    source = "sim:" + o.scene.string() + " path " + o.path + (o.no_prior ? " no prior" : " with prior");
    same_world_frame = true;
    for (size_t i = 0; i < seq->size(); ++i) {
      auto sf = seq->frame(i);
      truth.push_back({sf.frame.timestamp, sf.T_world_camera_true});
      const auto r = tracker.track(sf.frame);
      log.push_back(log_line(sf.frame, r));
      spdlog::debug("frame {}: {} ({} inliers, {:.1f} ms)", i, log.back().state, r.inliers, r.track_ms);
    }
    if (seq->reachable_frames() < static_cast<int>(seq->size()))
      spdlog::warn("the arm reaches {} of {} path poses; the others have no prior", seq->reachable_frames(),
                   seq->size());
  }
  const auto t1 = Clock::now();

  // Outputs.
  std::vector<slam::eval::StampedPose> est, kfs;
  const auto poses = tracker.final_poses();
  for (size_t i = 0; i < poses.size(); ++i) {
    if (tracker.records()[i].state == slam::tracking::TrackingState::kSkipped && tracker.map().empty()) continue;
    est.push_back({tracker.records()[i].timestamp, poses[i]});
  }
  for (const auto& k : tracker.map().keyframes()) kfs.push_back({k.timestamp, k.T_world_camera});
  const TrackSummary summary = summarise(log, tracker);
  try {
    std::filesystem::create_directories(o.out);
    slam::io::write_file_atomic(o.out / "trajectory.tum", hw::replay::tum_trajectory_text(est));
    slam::io::write_file_atomic(o.out / "keyframes.tum", hw::replay::tum_trajectory_text(kfs));
    write_cloud_ply(o.out / "cloud.ply", tracker.map());
    write_tracking_log(o.out / "tracking.txt", log);
    if (!truth.empty()) {
      const auto pair = slam::eval::associate(est, truth);
      if (pair.estimate.size() >= 3) {
        const auto e = slam::eval::trajectory_errors(pair);
        write_ate_json(o.out / "ate.json", e, summary, source, same_world_frame);
        char title[200];
        std::snprintf(title, sizeof title, "%s  ATE %.2f cm (aligned), %.2f cm (unaligned)",
                      same_world_frame ? "sim" : "TUM", e.ate_rmse_m * 100, e.ate_unaligned_rmse_m * 100);
        write_trajectory_png(o.out / "trajectory.png", pair,
                             same_world_frame ? slam::Isometry3::Identity() : e.T_truth_estimate, title);
        spdlog::info("ATE RMSE {:.2f} mm aligned, {:.2f} mm unaligned; RPE {:.2f} mm; {} pairs", e.ate_rmse_m * 1e3,
                     e.ate_unaligned_rmse_m * 1e3, e.rpe_trans_rmse_m * 1e3, e.pairs);
      } else {
        spdlog::warn("fewer than 3 frames have ground truth: no ate.json");
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "activemap track: %s\n", e.what());
    return kExitFailure;
  }
  spdlog::info("{} frames, {} tracked, {} keyframes, {} points; tracking {:.1f} ms/frame (median), BA {:.1f} ms "
               "(median of {})",
               summary.frames, summary.tracked_frames, summary.keyframes, summary.points, summary.track_ms_median,
               summary.ba_ms_median, summary.ba_runs);
  const auto t2 = Clock::now();
  RunInfo info;
  info.command = "track";
  info.argv = command_line();
  info.seed = std::to_string(topt.seed);
  info.wall_s = seconds(t0, t2);
  info.timings_s = {{"tracking", seconds(t0, t1)}, {"outputs", seconds(t1, t2)},
                    {"track_ms_median", summary.track_ms_median / 1e3}, {"ba_ms_median", summary.ba_ms_median / 1e3}};
  write_run_info(o.out, info);
  return summary.tracked_frames > 0 ? kExitOk : kExitFailure;
}

}  // namespace activemap::app
