// Camera tracking accuracy and speed: the TUM excerpts (fr1_xyz every 1st, 3rd, 6th frame;
// fr1_desk) and the simulated orbit with and without the arm prior. One iteration = one
// whole sequence; counters: ATE RMSE (cm, SE(3)-aligned; sim also unaligned), median
// tracking ms/frame (features + matching + pose, local BA excluded, one thread; wall clock
// and the thread's CPU time, which a loaded machine inflates less) and the
// local BA's median ms per keyframe. The Open3D peer runs in scripts/bench.sh.
// BM_TrackVsPlainTum times ours and the plain frame-to-frame floor in the same process on the
// same frames, one after the other in every iteration: ratio_to_plain = our mean CPU ms per
// frame / the floor's (ORB extraction included on both, our local BA excluded).
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include <algorithm>
#include <filesystem>
#include <optional>

#include "activemap/hw/replay/sim_sequence.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/slam/tracking/tracker.hpp"
#include "plain_frame_to_frame.hpp"

using namespace activemap;

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Run {
  std::vector<slam::eval::StampedPose> est;
  std::vector<double> track_ms, track_cpu_ms, ba_ms;
  int tracked = 0;
};

void add(Run* run, const slam::RgbdFrame& f, const slam::tracking::TrackResult& r) {
  run->track_ms.push_back(r.track_ms);
  run->track_cpu_ms.push_back(r.track_cpu_ms);
  if (r.ba_ms > 0) run->ba_ms.push_back(r.ba_ms);
  if (r.state == slam::tracking::TrackingState::kTracking || r.state == slam::tracking::TrackingState::kInitialised ||
      r.state == slam::tracking::TrackingState::kRelocalised)
    ++run->tracked;
  (void)f;
}

void finish(benchmark::State& state, Run& run, const slam::tracking::Tracker& tracker,
            const std::vector<slam::eval::StampedPose>& truth) {
  const auto poses = tracker.final_poses();
  run.est.clear();
  for (size_t i = 0; i < poses.size(); ++i) run.est.push_back({tracker.records()[i].timestamp, poses[i]});
  const auto e = slam::eval::trajectory_errors(slam::eval::associate(run.est, truth));
  state.counters["ate_cm"] = e.ate_rmse_m * 100;
  state.counters["ate_unaligned_cm"] = e.ate_unaligned_rmse_m * 100;
  state.counters["rpe_cm"] = e.rpe_trans_rmse_m * 100;
  state.counters["track_ms"] = median(run.track_ms);
  state.counters["track_cpu_ms"] = median(run.track_cpu_ms);
  state.counters["ba_ms"] = median(run.ba_ms);
  state.counters["frames"] = static_cast<double>(run.track_ms.size());
  state.counters["tracked"] = run.tracked;
}

// The excerpt `name` every `stride`-th frame (fr1 intrinsics); false (and the benchmark
// skipped with the reason) when it cannot be read.
bool open_tum(benchmark::State& state, const std::string& name, int stride,
              std::optional<hw::replay::TumFolderReader>* reader, std::vector<slam::RgbdFrame>* frames) {
  const auto dir = std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / ".." / "shared" / "data" / "rgbd" / name;
  hw::replay::TumReaderOptions o;
  o.intrinsics = hw::replay::intrinsics_from_option("fr1", nullptr);
  o.stride = stride;
  std::string err;
  auto r = hw::replay::TumFolderReader::open(dir, o, &err);
  if (!r) {
    state.SkipWithError(err.c_str());
    return false;
  }
  for (size_t i = 0; i < r->size(); ++i)
    if (auto f = r->read(i, &err)) frames->push_back(*f);
  reader->emplace(std::move(*r));
  return true;
}

void BM_TrackTum(benchmark::State& state, const std::string& name, int stride) {
  cv::setNumThreads(1);
  std::optional<hw::replay::TumFolderReader> reader;
  std::vector<slam::RgbdFrame> frames;
  if (!open_tum(state, name, stride, &reader, &frames)) return;
  for (auto _ : state) {
    slam::tracking::Tracker tracker;
    Run run;
    for (const auto& f : frames) add(&run, f, tracker.track(f));
    state.PauseTiming();
    finish(state, run, tracker, reader->groundtruth());
    state.ResumeTiming();
  }
  state.SetLabel(name + " every " + std::to_string(stride));
}

// The floor: plain ORB + PnP-RANSAC frame to frame (plain_frame_to_frame.hpp) on the same frames.
void BM_PlainFrameToFrameTum(benchmark::State& state, const std::string& name, int stride) {
  cv::setNumThreads(1);
  std::optional<hw::replay::TumFolderReader> reader;
  std::vector<slam::RgbdFrame> frames;
  if (!open_tum(state, name, stride, &reader, &frames)) return;
  std::vector<slam::Isometry3> poses;
  for (auto _ : state) poses = bench::plain_frame_to_frame(frames);
  std::vector<slam::eval::StampedPose> est;
  for (size_t i = 0; i < poses.size(); ++i) est.push_back({frames[i].timestamp, poses[i]});
  const auto e = slam::eval::trajectory_errors(slam::eval::associate(est, reader->groundtruth()));
  state.counters["ate_cm"] = e.ate_rmse_m * 100;
  state.counters["frames"] = static_cast<double>(frames.size());
  state.SetLabel(name + " every " + std::to_string(stride) + ", plain ORB + PnP-RANSAC frame to frame");
}

// Ours and the floor, one after the other on the same frames, every iteration; the mean
// per-frame time over all iterations (wall and thread CPU), its ratio, both ATEs.
void BM_TrackVsPlainTum(benchmark::State& state, const std::string& name, int stride) {
  cv::setNumThreads(1);
  std::optional<hw::replay::TumFolderReader> reader;
  std::vector<slam::RgbdFrame> frames;
  if (!open_tum(state, name, stride, &reader, &frames)) return;
  bench::FrameTime ours, plain;
  size_t ours_frames = 0, plain_frames = 0;
  double ours_ate = 0.0, plain_ate = 0.0;
  int tracked = 0;
  for (auto _ : state) {
    slam::tracking::Tracker tracker;
    Run run;
    for (const auto& f : frames) {
      const auto r = tracker.track(f);
      ours.wall_ms += r.track_ms;
      ours.cpu_ms += r.track_cpu_ms;
      ++ours_frames;
      add(&run, f, r);
    }
    std::vector<bench::FrameTime> times;
    const std::vector<slam::Isometry3> poses = bench::plain_frame_to_frame(frames, &times);
    for (const auto& t : times) {
      plain.wall_ms += t.wall_ms;
      plain.cpu_ms += t.cpu_ms;
      ++plain_frames;
    }
    state.PauseTiming();
    const auto tp = tracker.final_poses();
    std::vector<slam::eval::StampedPose> est, est_plain;
    for (size_t i = 0; i < tp.size(); ++i) est.push_back({tracker.records()[i].timestamp, tp[i]});
    for (size_t i = 0; i < poses.size(); ++i) est_plain.push_back({frames[i].timestamp, poses[i]});
    ours_ate = slam::eval::trajectory_errors(slam::eval::associate(est, reader->groundtruth())).ate_rmse_m;
    plain_ate = slam::eval::trajectory_errors(slam::eval::associate(est_plain, reader->groundtruth())).ate_rmse_m;
    tracked = run.tracked;
    state.ResumeTiming();
  }
  if (ours_frames == 0 || plain_frames == 0) return;
  const double n = static_cast<double>(ours_frames), m = static_cast<double>(plain_frames);
  state.counters["ours_ms"] = ours.wall_ms / n;
  state.counters["ours_cpu_ms"] = ours.cpu_ms / n;
  state.counters["plain_ms"] = plain.wall_ms / m;
  state.counters["plain_cpu_ms"] = plain.cpu_ms / m;
  state.counters["ratio_to_plain"] = (ours.cpu_ms / n) / (plain.cpu_ms / m);
  state.counters["ratio_to_plain_wall"] = (ours.wall_ms / n) / (plain.wall_ms / m);
  state.counters["ate_cm"] = ours_ate * 100;
  state.counters["plain_ate_cm"] = plain_ate * 100;
  state.counters["frames"] = static_cast<double>(frames.size());
  state.counters["tracked"] = tracked;
  state.SetLabel(name + " every " + std::to_string(stride) + ", ours then the plain floor, mean ms per frame");
}

void BM_TrackSimOrbit(benchmark::State& state, bool prior) {
  cv::setNumThreads(1);
  const auto scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/default.yaml");
  hw::replay::SimSequenceOptions o;
  o.path = "orbit";
  hw::replay::SimSequence seq(scene, o);
  std::vector<hw::FrameRead> frames;
  std::vector<slam::eval::StampedPose> truth;
  for (size_t i = 0; i < seq.frames(); ++i) {
    frames.push_back(seq.next());
    truth.push_back({frames.back().frame.timestamp, seq.path()[i]});
  }
  for (auto _ : state) {
    slam::tracking::TrackerOptions to;
    to.use_prior = prior;  // without: the first frame's prior anchors the world only
    slam::tracking::Tracker tracker(to);
    Run run;
    for (const auto& f : frames) add(&run, f.frame, tracker.track(f.frame));
    state.PauseTiming();
    finish(state, run, tracker, truth);
    state.ResumeTiming();
  }
  state.SetLabel(std::string("default scene, orbit, sensor noise, ") + (prior ? "arm prior" : "no prior"));
}
}  // namespace

int main(int argc, char** argv) {
  for (int stride : {1, 3, 6})
    benchmark::RegisterBenchmark(("BM_TrackTum/fr1_xyz/" + std::to_string(stride)).c_str(), BM_TrackTum,
                                 "tum_fr1_xyz_37f", stride)
        ->Unit(benchmark::kMillisecond)->Iterations(3);
  benchmark::RegisterBenchmark("BM_TrackTum/fr1_desk/1", BM_TrackTum, "tum_fr1_desk_9f", 1)
      ->Unit(benchmark::kMillisecond)->Iterations(3);
  for (int stride : {1, 3, 6})
    benchmark::RegisterBenchmark(("BM_PlainFrameToFrameTum/fr1_xyz/" + std::to_string(stride)).c_str(),
                                 BM_PlainFrameToFrameTum, "tum_fr1_xyz_37f", stride)
        ->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("BM_PlainFrameToFrameTum/fr1_desk/1", BM_PlainFrameToFrameTum, "tum_fr1_desk_9f", 1)
      ->Unit(benchmark::kMillisecond)->Iterations(1);
  for (int stride : {1, 3, 6})
    benchmark::RegisterBenchmark(("BM_TrackVsPlainTum/fr1_xyz/" + std::to_string(stride)).c_str(), BM_TrackVsPlainTum,
                                 "tum_fr1_xyz_37f", stride)
        ->Unit(benchmark::kMillisecond)->Iterations(3);
  benchmark::RegisterBenchmark("BM_TrackVsPlainTum/fr1_desk/1", BM_TrackVsPlainTum, "tum_fr1_desk_9f", 1)
      ->Unit(benchmark::kMillisecond)->Iterations(3);
  benchmark::RegisterBenchmark("BM_TrackSimOrbit/prior", BM_TrackSimOrbit, true)->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::RegisterBenchmark("BM_TrackSimOrbit/no_prior", BM_TrackSimOrbit, false)
      ->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
