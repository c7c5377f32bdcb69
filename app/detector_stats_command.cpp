// activemap detector-stats: FastestDet on the simulator's renders against the true boxes,
// and the jitter-model parameters fitted to what it does (hw/sim/detector_calibration.hpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/core/utility.hpp>
#include <random>
#include <sstream>

#include "activemap/hw/replay/fastestdet_detector.hpp"
#include "activemap/hw/sim/detector_calibration.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/atomic_file.hpp"
#include "activemap/slam/nbv/init_views.hpp"
#include "commands.hpp"
#include "run_info.hpp"
#include "output_folder.hpp"

namespace activemap::app {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The scene files: each --scenes is a YAML file or a folder of them (sorted).
std::vector<std::filesystem::path> scene_files(const std::vector<std::filesystem::path>& inputs, std::string* error) {
  std::vector<std::filesystem::path> out;
  for (const auto& p : inputs) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::filesystem::path> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(p, ec))
        if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") in_dir.push_back(e.path());
      std::sort(in_dir.begin(), in_dir.end());
      if (in_dir.empty()) {
        *error = "--scenes " + p.string() + ": no .yaml files in the folder";
        return {};
      }
      out.insert(out.end(), in_dir.begin(), in_dir.end());
    } else if (std::filesystem::is_regular_file(p, ec)) {
      out.push_back(p);
    } else {
      *error = "--scenes " + p.string() + ": no such file or folder";
      return {};
    }
  }
  return out;
}

// n cameras 0.3-0.7 m from uniform desk points, 35-80 deg below the horizontal, any azimuth.
std::vector<slam::Isometry3> random_views(const hw::sim::Scene& s, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<slam::Isometry3> out;
  const Eigen::Vector2d lo = s.desk.min_corner(), hi = s.desk.max_corner();
  while (static_cast<int>(out.size()) < n) {
    const Eigen::Vector3d target(lo.x() + (hi.x() - lo.x()) * unit(rng), lo.y() + (hi.y() - lo.y()) * unit(rng),
                                 s.desk.height);
    const double dist = 0.3 + 0.4 * unit(rng), down = (35.0 + 45.0 * unit(rng)) * kDeg,
                 az = 2.0 * std::numbers::pi * unit(rng);
    const Eigen::Vector3d eye =
        target + dist * Eigen::Vector3d(std::cos(down) * std::cos(az), std::cos(down) * std::sin(az), std::sin(down));
    slam::Isometry3 T;
    if (slam::camera_look_at(eye, target, &T)) out.push_back(T);
  }
  return out;
}

// FastestDet's time per frame on `bgr` (ms, median of 15 after 3 warm-up runs) with
// `threads` OpenCV threads (-1 = OpenCV's default).
double fastestdet_ms(const cv::Mat& bgr, int threads) {
  const int before = cv::getNumThreads();
  cv::setNumThreads(threads);
  hw::replay::FastestDetDetector det;
  std::vector<double> ms;
  for (int k = 0; k < 18; ++k) {
    const auto t = std::chrono::steady_clock::now();
    (void)det.detect(bgr);
    if (k >= 3) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
  }
  cv::setNumThreads(before);
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// "a:b,c:d" -> {a: b, c: d}; nullopt on a pair without a name on each side.
std::optional<std::map<std::string, std::string>> parse_class_map(const std::string& text) {
  std::map<std::string, std::string> out;
  std::stringstream ss(text);
  std::string pair;
  while (std::getline(ss, pair, ',')) {
    const auto colon = pair.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == pair.size()) return std::nullopt;
    out[pair.substr(0, colon)] = pair.substr(colon + 1);
  }
  if (out.empty()) return std::nullopt;
  return out;
}

}  // namespace

int run_detector_stats(const DetectorStatsOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  auto bad = [](const std::string& m) {
    std::fprintf(stderr, "activemap detector-stats: %s\n", m.c_str());
    return kExitBadInput;
  };
  if (o.scenes.empty()) return bad("give --scenes FILE_OR_DIR (repeatable)");
  if (o.views != "init" && o.views != "random") return bad("--views '" + o.views + "': give init or random");
  if (o.views_per_scene < 0) return bad("--views-per-scene must be >= 0");
  if (o.out.empty()) return bad("give --out DIR");
  std::optional<std::map<std::string, std::string>> class_map;
  if (!o.classes.empty()) {
    class_map = parse_class_map(o.classes);
    if (!class_map) return bad("--classes '" + o.classes + "': give \"detector name:scene class,...\"");
  }
  std::string error;
  const auto files = scene_files(o.scenes, &error);
  if (files.empty()) return bad(error);
  std::vector<hw::sim::Scene> scenes;
  for (const auto& f : files) {
    hw::sim::SceneLoadResult r = hw::sim::load_scene(f);
    if (!r.scene) {
      for (const auto& e : r.errors) std::fprintf(stderr, "activemap detector-stats: %s\n", e.str().c_str());
      return kExitBadInput;
    }
    if (class_map) r.scene->detector.classes = *class_map;
    scenes.push_back(std::move(*r.scene));
  }

  hw::sim::DetectorStatsAccumulator acc30(0.3), acc50(0.5);
  std::mt19937_64 rng(o.seed);
  int frames = 0;
  double detect_s = 0.0;
  cv::Mat last_bgr;
  for (size_t si = 0; si < scenes.size(); ++si) {
    const hw::sim::Scene& scene = scenes[si];
    std::vector<slam::Isometry3> poses =
        slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height,
                              scene.arm.T_world_base.translation().head<2>());
    if (o.views == "random") {
      const auto more = random_views(scene, o.views_per_scene, rng);
      poses.insert(poses.end(), more.begin(), more.end());
    }
    hw::sim::SimCameraOptions copt;
    copt.seed = o.seed;
    copt.masks = false;
    copt.detector_model = hw::sim::DetectorModel::kOnnx;
    std::unique_ptr<hw::sim::SimCamera> camera;
    try {
      camera = std::make_unique<hw::sim::SimCamera>(scene, copt);
      for (size_t i = 0; i < poses.size(); ++i) {
        const auto td = std::chrono::steady_clock::now();
        const hw::sim::SimFrame f = camera->capture(poses[i], i);
        detect_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - td).count();
        std::vector<bool> outside(scene.objects.size() + 1, false);
        for (size_t k = 0; k < scene.objects.size(); ++k)
          outside[k + 1] = hw::sim::solid_leaves_image(scene.objects[k], scene.T_world_object(k), poses[i], f.K);
        const auto truth = hw::sim::true_boxes(f.ids, camera->class_of_id(), scene.detector.min_pixels, outside);
        last_bgr = f.bgr;
        acc30.add_frame(truth, f.detections);
        acc50.add_frame(truth, f.detections);
        ++frames;
      }
    } catch (const render::RenderError& e) {
      std::fprintf(stderr, "activemap detector-stats: the renderer failed: %s\n", e.what());
      return kExitFailure;
    } catch (const hw::replay::DetectorError& e) {
      std::fprintf(stderr, "activemap detector-stats: %s\n", e.what());
      return kExitBadInput;
    }
    spdlog::info("{}: {} views", scene.file.filename().string(), poses.size());
  }
  const hw::sim::DetectorStats s30 = acc30.stats(), s50 = acc50.stats();
  const hw::sim::DetectorSpec fitted = hw::sim::fit_jitter_model(s30, hw::sim::DetectorSpec{});
  double ms_one = 0.0, ms_default = 0.0;
  if (!last_bgr.empty()) {
    ms_one = fastestdet_ms(last_bgr, 1);
    ms_default = fastestdet_ms(last_bgr, -1);
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  std::string md = hw::sim::stats_markdown(s30, s50, fitted);
  char timing[200];
  std::snprintf(timing, sizeof timing, "\nFastestDet per %dx%d frame: %.1f ms on one thread, %.1f ms with OpenCV's "
                "default threads (%d).\n", last_bgr.cols, last_bgr.rows, ms_one, ms_default, cv::getNumThreads());
  md += timing;
  md += "\nScenes:";
  for (const auto& f : files) md += " " + f.string();
  md += "\n";
  slam::io::write_file_atomic(o.out / "stats.json", hw::sim::stats_json(s30, s50, fitted));
  slam::io::write_file_atomic(o.out / "stats.md", md);
  slam::io::write_file_atomic(o.out / "detector.yaml", hw::sim::detector_yaml(fitted));
  RunInfo info;
  info.command = "detector-stats";
  info.seed = std::to_string(o.seed);
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  info.timings_s = {{"render_and_detect", detect_s},
                    {"fastestdet_per_frame_1_thread", ms_one / 1000.0},
                    {"fastestdet_per_frame_default_threads", ms_default / 1000.0}};
  write_run_info(o.out, info);
  std::printf("%d frames of %zu scenes -> %s%s%s", frames, files.size(), shown_path(o.out).c_str(), timing,
              hw::sim::detector_yaml(fitted).c_str());
  return kExitOk;
}

}  // namespace activemap::app
