// AR composite frames per second at 640x480 (camera image as background, the default
// scene's solids into the depth buffer, one virtual model lit with its contact shadow,
// read back): the 75k-triangle 2CylinderEngine.glb, the warfare tank and the railgun
// tank. The camera image is rendered once beforehand (its cost is BM_Render's); the
// paper reports 25 ms per rendered AR frame.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/ar_compositor.hpp"

using namespace activemap;

namespace {
void composite(benchmark::State& state, const std::string& model_file, bool sensor_depth) {
  const std::filesystem::path root(ACTIVEMAP_SOURCE_DIR);
  const hw::sim::Scene scene = hw::sim::load_scene_or_throw(root / "assets/scenes/default.yaml");
  hw::sim::SimCameraOptions o;
  o.sensor_noise = false;
  o.detector_noise = false;
  o.masks = false;
  hw::sim::SimCamera camera(scene, o);
  slam::Isometry3 T;
  slam::camera_look_at({0.05, 0.1, 0.35}, {0.38, 0.06, 0.03}, &T);
  const hw::sim::SimFrame frame = camera.capture(T, 0);

  const render::GltfModel model = render::load_gltf(root / model_file);
  render::ArCompositor ar;
  const int id = ar.add_model(model);
  std::vector<render::ArSolid> solids;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    render::ArSolid s;
    s.kind = scene.objects[i].shape == hw::sim::Shape::kCylinder ? render::ArSolid::Kind::cylinder
                                                                  : render::ArSolid::Kind::cuboid;
    s.T_world_solid = scene.T_world_object(i);
    s.half_extents = scene.objects[i].half_extents();
    solids.push_back(s);
  }
  ar.set_solids(solids);
  // y up -> z up, longest extent 0.15 m, resting on the desk at (0.38, 0.06).
  const Eigen::Vector3f size = model.bounds.sizes();
  const float s = 0.15f / std::max({size.x(), size.y(), size.z()});
  Eigen::Matrix4f M = Eigen::Matrix4f::Identity();
  M.topLeftCorner<3, 3>() << s, 0, 0, 0, 0, -s, 0, s, 0;
  const Eigen::Vector3f c = model.bounds.center();
  M.block<3, 1>(0, 3) = Eigen::Vector3f(0.38f, 0.06f, 0.0f) - M.topLeftCorner<3, 3>() * Eigen::Vector3f(c.x(), model.bounds.min().y(), c.z());
  const render::RenderCamera rc{scene.camera.intrinsics, T, scene.camera.near_m, scene.camera.far_m};
  render::ArOptions opt;
  if (sensor_depth) opt.occlusion = render::ArOcclusion::sensor_depth;
  for (auto _ : state) {
    const render::ArFrame f = ar.compose(rc, frame.bgr, {{id, M}}, opt, frame.depth);
    benchmark::DoNotOptimize(f.bgr.data);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.SetLabel(std::to_string(model.triangle_count()) + " triangles, " + ar.renderer_name());
}
}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_ArComposite/2CylinderEngine", composite,
                               "assets/models/glb/khronos/2CylinderEngine.glb", false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ArComposite/warfare_tank", composite, "assets/models/glb/tank/warfare_tank.glb",
                               false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ArComposite/railgun_tank", composite, "assets/models/glb/tank/railgun_tank.glb",
                               false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_ArCompositeSensorDepth/warfare_tank", composite,
                               "assets/models/glb/tank/warfare_tank.glb", true)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
