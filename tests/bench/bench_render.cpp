// Frames per second of the simulated camera at 640x480 (RGB + depth + ids rendered and
// read back) for every shipped scene; noise off (pure render) and, for the default
// scene, with the sensor and detector models on (BM_RenderWithNoise: the boxes only;
// BM_RenderWithNoiseMasks: with the instance masks, as the sessions take the frames).
// Rate = 1 / wall-clock time; cpu_ms = the process's CPU time per frame, all threads
// (llvmpipe's rasteriser threads and the noise thread included): on a loaded machine the
// wall clock depends on the load, the CPU time much less.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <filesystem>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"

using namespace activemap;

namespace {
double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

void render_scene(benchmark::State& state, const std::string& file, bool noise, bool masks) {
  const hw::sim::Scene scene = hw::sim::load_scene_or_throw(std::filesystem::path(ACTIVEMAP_SOURCE_DIR) / file);
  hw::sim::SimCameraOptions o;
  o.sensor_noise = noise;
  o.detector_noise = noise;
  o.masks = masks;
  hw::sim::SimCamera camera(scene, o);
  slam::Isometry3 T;
  slam::camera_look_at({0.15, 0.2, 0.45}, {0.42, 0.0, 0.0}, &T);
  uint64_t i = 0;
  const double cpu0 = process_cpu_ms();
  for (auto _ : state) {
    const auto f = camera.capture(T, i++);
    benchmark::DoNotOptimize(f.depth.data);
  }
  state.counters["cpu_ms"] = (process_cpu_ms() - cpu0) / static_cast<double>(std::max<int64_t>(1, state.iterations()));
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetLabel(std::to_string(scene.objects.size()) + " objects, " + camera.renderer_name());
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_Render/default", render_scene, "assets/scenes/default.yaml", false, false)
      ->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_RenderWithNoise/default", render_scene, "assets/scenes/default.yaml", true, false)
      ->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("BM_RenderWithNoiseMasks/default", render_scene, "assets/scenes/default.yaml", true,
                               true)
      ->Unit(benchmark::kMillisecond)->UseRealTime();
  for (int k = 1; k <= 7; ++k) {
    const std::string f = "assets/scenes/paper/scene" + std::to_string(k) + ".yaml";
    benchmark::RegisterBenchmark(("BM_Render/scene" + std::to_string(k)).c_str(), render_scene, f, false, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
