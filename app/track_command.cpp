// activemap track: the camera's path (pipeline::TrackingSession) on a TUM RGB-D folder, a ROS
// bag, the simulator along a scripted path or a live OpenNI2 camera (until Ctrl-C), with
// tracked, ground-truth or arm (FK) poses; writes the trajectory, keyframes and point map
// (tracked), the per-frame log and, with truth, the errors.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_frame_source.hpp"
#include "activemap/pipeline/options_io.hpp"
#include "activemap/pipeline/sim/scene_evaluation.hpp"
#include "activemap/pipeline/tracking_session.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "bag_input.hpp"
#include "commands.hpp"
#include "live_input.hpp"
#include "pose_choice.hpp"
#include "sim_input.hpp"
#include "run_info.hpp"
#include "scene_input.hpp"
#include "track_outputs.hpp"
#include "tum_input.hpp"
#include "output_folder.hpp"

namespace activemap::app {

int run_track(const TrackOptions& o) {
  const auto t0 = Clock::now();
  const bool simulated = o.tum.empty() && o.bag.file.empty() && !o.live;
  if (o.live && !live_poses_ok("track", o.poses)) return kExitBadInput;
  const auto poses = choose_poses("track", o.poses, "tracked", simulated);
  if (!poses) return kExitBadInput;
  pipeline::TrackedPoseOptions topt;
  topt.tracker.local_ba = !o.no_ba;
  topt.tracker.use_prior = !o.no_prior;
  if (o.seed) topt.tracker.seed = *o.seed;

  std::unique_ptr<hw::FrameSource> frames;
  std::optional<hw::sim::Scene> scene;
  std::unique_ptr<pipeline::Evaluation> evaluation;
  const hw::replay::SimSequence* sequence = nullptr;  // simulator: for the reach warning
  std::vector<slam::eval::StampedPose> groundtruth;  // TUM: the folder's, in its own world frame
  std::string source;
  bool same_world_frame = false;
  if (o.live) {
    int rc = kExitOk;
    frames = open_live_source_for_command("track", o.live_device, o.intrinsics, o.max_frames, &rc);
    if (!frames) return rc;
    source = frames->name();
  } else if (!o.bag.file.empty()) {
    auto bag = open_bag_input_for_command("track", o.bag, o.intrinsics, o.stride, o.max_frames,
                                          *poses == "groundtruth");
    if (!bag) return kExitBadInput;
    source = "bag:" + o.bag.file.string() + (o.stride > 1 ? " stride " + std::to_string(o.stride) : "");
    groundtruth = std::move(bag->groundtruth);
    frames = std::move(bag->frames);
  } else if (!simulated) {
    auto tum = open_tum_source_for_command("track", o.tum, o.intrinsics, o.stride, o.max_frames);
    if (!tum) return kExitBadInput;
    spdlog::info("TUM folder {}: {} frames (stride {}), intrinsics {}, {} ground-truth poses", o.tum.string(),
                 tum->reader().size(), o.stride, tum->reader().intrinsics().name, tum->reader().groundtruth().size());
    source = "tum:" + o.tum.string() + (o.stride > 1 ? " stride " + std::to_string(o.stride) : "");
    groundtruth = tum->reader().groundtruth();
    frames = std::make_unique<hw::replay::TumFrameSource>(std::move(*tum));
  } else {
    scene = load_scene_for_command(o.scene);
    if (!scene) return kExitBadInput;
    hw::replay::SimSequenceOptions so;
    so.path = o.path;
    so.frames = o.frames;
    so.noise = !o.no_noise;
    so.prior = true;  // the first frame is anchored on the prior even with --no-prior
    so.seed = o.seed;
    int rc = kExitOk;
    auto sim = open_sim_sequence_for_command("track", *scene, so, &rc);
    if (!sim) return rc;
    spdlog::info("simulator: {} path, {} frames, noise {}, prior {}", o.path, sim->sequence->frames(),
                 o.no_noise ? "off" : "on", o.no_prior ? "first frame only" : "on");
    source = "sim:" + o.scene.string() + " path " + o.path + (o.no_prior ? " no prior" : " with prior");
    same_world_frame = true;
    groundtruth = sim->truth;
    evaluation = std::move(sim->evaluation);
    sequence = sim->sequence.get();
    frames = std::move(sim->sequence);
  }
  std::unique_ptr<pipeline::PoseSource> pose_source;
  const pipeline::TrackedPoses* tracked = nullptr;
  if (*poses == "tracked") {
    auto t = std::make_unique<pipeline::TrackedPoses>(topt);
    tracked = t.get();
    pose_source = std::move(t);
  } else if (*poses == "arm") {
    pose_source = std::make_unique<pipeline::ArmPoses>();
  } else {
    auto t = pipeline::TrajectoryPoses::make(groundtruth, "groundtruth");
    if (!t) {
      std::fprintf(stderr, "activemap track: --poses groundtruth: %s\n", t.why().c_str());
      return kExitBadInput;
    }
    pose_source = std::make_unique<pipeline::TrajectoryPoses>(std::move(*t));
  }
  pipeline::TrackingSession session(*frames, *pose_source, evaluation.get());
  session.run();
  if (session.bad_frames() > 0) spdlog::warn("{} frames could not be read and were passed over", session.bad_frames());
  if (sequence && sequence->reachable_frames() < static_cast<int>(sequence->frames()))
    spdlog::warn("the arm reaches {} of {} path poses; the others have no prior", sequence->reachable_frames(),
                 sequence->frames());
  const auto t1 = Clock::now();

  // Outputs.
  const std::vector<slam::eval::StampedPose> est = session.trajectory();
  std::vector<slam::eval::StampedPose> kfs;
  if (tracked)
    for (const auto& k : tracked->tracker().map().keyframes()) kfs.push_back({k.timestamp, k.T_world_camera});
  const std::vector<slam::eval::StampedPose>& truth = simulated ? session.truth() : groundtruth;
  const TrackSummary summary = summarise(session.log(), tracked ? &tracked->tracker() : nullptr);
  std::string written = "trajectory.tum, tracking.txt";
  try {
    std::filesystem::create_directories(o.out);
    slam::io::write_file_atomic(o.out / "trajectory.tum", hw::replay::tum_trajectory_text(est));
    if (tracked) {
      slam::io::write_file_atomic(o.out / "keyframes.tum", hw::replay::tum_trajectory_text(kfs));
      write_cloud_ply(o.out / "cloud.ply", tracked->tracker().map());
      written += ", keyframes.tum, cloud.ply";
    }
    write_tracking_log(o.out / "tracking.txt", session.log());
    if (!truth.empty()) {
      const auto pair = slam::eval::associate(est, truth);
      if (pair.estimate.size() >= 3) {
        const auto e = slam::eval::trajectory_errors(pair);
        write_ate_json(o.out / "ate.json", e, summary, source, same_world_frame);
        char title[200];
        std::snprintf(title, sizeof title, "%s  ATE %.2f cm (aligned), %.2f cm (unaligned)",
                      same_world_frame ? "sim" : o.bag.file.empty() ? "TUM" : "bag", e.ate_rmse_m * 100,
                      e.ate_unaligned_rmse_m * 100);
        write_trajectory_png(o.out / "trajectory.png", pair,
                             same_world_frame ? slam::Isometry3::Identity() : e.T_truth_estimate, title);
        written += ", ate.json, trajectory.png";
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
  info.seed = std::to_string(topt.tracker.seed);
  info.config = {{"source", frames->name()}, {"poses", *poses}};
  if (tracked) info.config["tracking"] = pipeline::to_json(topt);
  info.wall_s = std::chrono::duration<double>(t2 - t0).count();
  info.timings_s = {{"tracking", std::chrono::duration<double>(t1 - t0).count()},
                    {"outputs", std::chrono::duration<double>(t2 - t1).count()},
                    {"track_ms_median", summary.track_ms_median / 1e3},
                    {"ba_ms_median", summary.ba_ms_median / 1e3}};
  write_run_info(o.out, info);
  std::printf("%d frames, %d with a pose (%s); wrote %s/{%s, run.json}\n", summary.frames, summary.tracked_frames,
              poses->c_str(), shown_path(o.out).c_str(), written.c_str());
  return summary.tracked_frames > 0 ? kExitOk : kExitFailure;
}

}  // namespace activemap::app
