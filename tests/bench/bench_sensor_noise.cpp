// The sensor noise model on one rendered 640x480 frame of the default scene, part by part:
// the depth model (edges, range, Gaussian + disparity quantisation), the RGB noise, and the
// detector from the rendered ids (the rest of SimCamera::capture's cost beyond rendering).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sensor_noise.hpp"
#include "activemap/hw/sim/sensor_noise_normal_stream.hpp"
#include "activemap/hw/sim/sensor_noise_reference.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/hw/sim/sim_detector.hpp"

using namespace activemap;

namespace {
struct Rendered {
  hw::sim::Scene scene;
  hw::sim::SimFrame frame;
  std::vector<std::string> class_of_id;
};

const Rendered& rendered() {
  static const Rendered r = [] {
    Rendered out;
    out.scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / "assets/scenes/default.yaml");
    hw::sim::SimCameraOptions o;
    o.sensor_noise = false;
    o.detector_noise = false;
    hw::sim::SimCamera camera(out.scene, o);
    slam::Isometry3 T;
    slam::camera_look_at({0.15, 0.2, 0.45}, {0.42, 0.0, 0.0}, &T);
    out.frame = camera.capture(T, 0);
    out.class_of_id.assign(out.scene.objects.size() + 1, "");
    for (size_t i = 0; i < out.scene.objects.size(); ++i) out.class_of_id[i + 1] = out.scene.objects[i].class_name;
    return out;
  }();
  return r;
}

void depth_noise(benchmark::State& state) {
  const Rendered& r = rendered();
  uint64_t seed = 1;
  for (auto _ : state) {
    const cv::Mat d = hw::sim::apply_depth_noise(r.frame.depth_clean, r.scene.noise, r.frame.K.fx, seed++);
    benchmark::DoNotOptimize(d.data);
  }
}

void rgb_noise(benchmark::State& state) {
  const Rendered& r = rendered();
  uint64_t seed = 1;
  for (auto _ : state) {
    const cv::Mat c = hw::sim::apply_rgb_noise(r.frame.bgr, r.scene.noise, seed++);
    benchmark::DoNotOptimize(c.data);
  }
}

void depth_noise_reference(benchmark::State& state) {
  const Rendered& r = rendered();
  uint64_t seed = 1;
  for (auto _ : state) {
    const cv::Mat d = hw::sim::reference::apply_depth_noise(r.frame.depth_clean, r.scene.noise, r.frame.K.fx, seed++);
    benchmark::DoNotOptimize(d.data);
  }
}

void rgb_noise_reference(benchmark::State& state) {
  const Rendered& r = rendered();
  uint64_t seed = 1;
  for (auto _ : state) {
    const cv::Mat c = hw::sim::reference::apply_rgb_noise(r.frame.bgr, r.scene.noise, seed++);
    benchmark::DoNotOptimize(c.data);
  }
}

void normal_draws(benchmark::State& state) {
  std::vector<float> row(640);
  uint64_t seed = 1;
  for (auto _ : state) {
    hw::sim::NormalStream s(seed++);
    for (int v = 0; v < 480; ++v) s.fill(row.data(), 640);
    benchmark::DoNotOptimize(row.data());
  }
}

void normal_draws_cv(benchmark::State& state) {
  cv::Mat m(480, 640, CV_32F);
  uint64_t seed = 1;
  for (auto _ : state) {
    cv::RNG(seed++).fill(m, cv::RNG::NORMAL, 0.0, 1.0);
    benchmark::DoNotOptimize(m.data);
  }
}

void detector(benchmark::State& state) {
  const Rendered& r = rendered();
  hw::sim::SimDetectorOptions o;
  o.with_masks = false;
  uint64_t seed = 1;
  for (auto _ : state) {
    const auto d = hw::sim::detect_from_ids(r.frame.ids, r.class_of_id, r.scene.detector, o, seed++);
    benchmark::DoNotOptimize(d.data());
  }
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_DepthNoise/default", depth_noise)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RgbNoise/default", rgb_noise)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_DepthNoiseReference/default", depth_noise_reference)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_RgbNoiseReference/default", rgb_noise_reference)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_NormalDraws/640x480", normal_draws)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_NormalDrawsCvRng/640x480", normal_draws_cv)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_DetectFromIds/default", detector)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
