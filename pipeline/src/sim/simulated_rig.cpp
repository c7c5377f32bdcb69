#include "activemap/pipeline/sim/simulated_rig.hpp"

#include <exception>

#include "activemap/hw/arm/scene_arm.hpp"
#include "activemap/hw/replay/detection_source.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/wrist_camera.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/seed_mix.hpp"

namespace activemap::pipeline::sim {

Result<std::unique_ptr<SimulatedRig>> SimulatedRig::open(const std::filesystem::path& scene_file,
                                                         SimulatedRigOptions options) {
  hw::sim::SceneLoadResult loaded = hw::sim::load_scene(scene_file);
  if (!loaded.scene) {
    std::string why;
    for (const auto& e : loaded.errors) why += (why.empty() ? "" : "\n") + e.str();
    return Status::bad_input(why);
  }
  return make(*loaded.scene, options);
}

Result<std::unique_ptr<SimulatedRig>> SimulatedRig::make(const hw::sim::Scene& scene, SimulatedRigOptions options) {
  std::unique_ptr<SimulatedRig> rig(new SimulatedRig());
  rig->scene_ = scene;
  if (options.detector_model) rig->scene_.detector.model = *options.detector_model;
  const hw::sim::Scene& s = rig->scene_;
  try {
    rig->model_ = std::make_unique<hw::arm::ArmModel>(hw::arm::load_arm_model(s.arm));
    rig->arm_ = std::make_unique<hw::SimArm>(*rig->model_, rig->model_->home(), s.arm.encoder_noise_rad,
                                             slam::mix_seed(s.arm.seed, options.arm_seed));
  } catch (const std::exception& e) {
    return Status::bad_input(s.file.string() + ": the arm: " + e.what());
  }
  hw::sim::SimCameraOptions co;
  co.sensor_noise = options.noise;
  co.detector_noise = options.noise;
  co.seed = options.noise_seed;
  try {
    rig->camera_ = std::make_unique<hw::sim::WristCamera>(s, co, *rig->arm_);
  } catch (const render::RenderError& e) {
    return Status::failure("the renderer failed: " + std::string(e.what()));
  } catch (const std::exception& e) {
    return Status::bad_input(s.file.string() + ": " + e.what());
  }
  rig->detections_ = hw::replay::make_frame_detections();
  const hw::sim::WristCamera* camera = rig->camera_.get();
  rig->evaluation_ = std::make_unique<SceneEvaluation>(
      s, [camera](const slam::RgbdFrame& f) { return camera->true_T_world_camera(f.index); }, rig->model_.get());
  return rig;
}

SimulatedRig::~SimulatedRig() = default;

hw::FrameSource& SimulatedRig::camera() { return *camera_; }
hw::Arm& SimulatedRig::arm() { return *arm_; }
hw::DetectionSource& SimulatedRig::detections() { return *detections_; }

Workspace SimulatedRig::workspace() const {
  Workspace w;
  w.desk_centre = scene_.desk.centre;
  w.desk_size = scene_.desk.size;
  w.desk_height = scene_.desk.height;
  return w;
}

}  // namespace activemap::pipeline::sim
