// Frames per second of the simulated camera at 640x480 (RGB + depth + ids rendered and
// read back) for every shipped scene; noise off (pure render) and, for the default
// scene, with the sensor and detector models on.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"

using namespace activemap;

namespace {
void render_scene(benchmark::State& state, const std::string& file, bool noise) {
  const hw::sim::Scene scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / file);
  hw::sim::SimCameraOptions o;
  o.sensor_noise = noise;
  o.detector_noise = noise;
  o.masks = false;
  hw::sim::SimCamera camera(scene, o);
  slam::Isometry3 T;
  slam::camera_look_at({0.15, 0.2, 0.45}, {0.42, 0.0, 0.0}, &T);
  uint64_t i = 0;
  for (auto _ : state) {
    const auto f = camera.capture(T, i++);
    benchmark::DoNotOptimize(f.depth.data);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetLabel(std::to_string(scene.objects.size()) + " objects, " + camera.renderer_name());
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_Render/default", render_scene, "assets/scenes/default.yaml", false)
      ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  benchmark::RegisterBenchmark("BM_RenderWithNoise/default", render_scene, "assets/scenes/default.yaml", true)
      ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  for (int k = 1; k <= 7; ++k) {
    const std::string f = "assets/scenes/paper/scene" + std::to_string(k) + ".yaml";
    benchmark::RegisterBenchmark(("BM_Render/scene" + std::to_string(k)).c_str(), render_scene, f, false)
        ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
