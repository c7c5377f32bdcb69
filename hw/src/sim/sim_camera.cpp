#include "activemap/hw/sim/sim_camera.hpp"

#include <future>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "activemap/hw/arm/arm_link_meshes.hpp"
#include "activemap/hw/arm/arm_model.hpp"

#include "activemap/hw/replay/fastestdet_detector.hpp"
#include "activemap/hw/replay/image_file.hpp"
#include "activemap/hw/asset_paths.hpp"
#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sensor_noise.hpp"
#include "activemap/hw/sim/sim_detector.hpp"
#include "activemap/render/mesh_data.hpp"
#include "activemap/render/recycled_images.hpp"

namespace activemap::hw::sim {

namespace {
int load_texture(render::OffscreenRenderer& r, const std::filesystem::path& p,
                 std::map<std::string, int>* cache) {
  if (p.empty()) return -1;
  if (auto it = cache->find(p.string()); it != cache->end()) return it->second;
  std::string why;
  const cv::Mat img = replay::read_image_file(p, cv::IMREAD_COLOR, &why);
  if (img.empty()) throw std::runtime_error("cannot read texture " + why);
  const int id = r.add_texture(img);
  cache->emplace(p.string(), id);
  return id;
}

Eigen::Matrix4f to_matrix(const slam::Isometry3& T) { return T.matrix().cast<float>(); }
}  // namespace

struct SimCamera::ArmMeshes {
  std::vector<arm::ArmLinkMesh> meshes;
  std::vector<int> render_mesh;  // renderer mesh id of each
};

SimCamera::SimCamera(const Scene& scene, SimCameraOptions options)
    : scene_(scene), options_(options), renderer_(std::make_unique<render::OffscreenRenderer>()) {
  if (detector_model() == DetectorModel::kRealistic) {
    // The preset's parameters; the scene's seed and switch stay (docs/simulator.md).
    const DetectorSpec own = scene_.detector;
    scene_.detector = load_detector_preset(asset_root() / "detector" / "realistic.yaml");
    scene_.detector.seed = own.seed;
    scene_.detector.enabled = own.enabled;
    if (scene_.detector.confusions.empty()) scene_.detector.confusions = own.confusions;
    scene_.detector.model = DetectorModel::kJitter;
    options_.detector_model.reset();
  }
  std::map<std::string, int> textures;
  std::vector<render::RenderItem> items;

  // The desk: a slab whose top surface is at desk.height.
  const DeskSpec& d = scene_.desk;
  {
    render::RenderItem it;
    it.mesh = renderer_->add_mesh(render::make_cuboid(
        Eigen::Vector3d(0.5 * d.size.x(), 0.5 * d.size.y(), 0.5 * d.thickness), d.texture_tile_m));
    it.texture = load_texture(*renderer_, d.texture, &textures);
    it.colour = it.texture >= 0 ? Eigen::Vector3f(1, 1, 1) : Eigen::Vector3f(0.55f, 0.45f, 0.35f);
    slam::Isometry3 T = slam::Isometry3::Identity();
    T.translation() = Eigen::Vector3d(d.centre.x(), d.centre.y(), d.height - 0.5 * d.thickness);
    it.T_world_model = to_matrix(T);
    it.instance_id = kDeskInstanceId;
    it.specular = 0.05f;
    items.push_back(it);
  }
  class_of_id_.assign(scene_.objects.size() + 1, "");
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    const SceneObject& o = scene_.objects[i];
    class_of_id_[i + 1] = o.class_name;
    render::RenderItem it;
    const slam::Isometry3 T_world_object = scene_.T_world_object(i);
    if (o.is_mesh()) {
      if (!o.mesh_data) throw std::runtime_error("object '" + o.name + "': mesh not loaded");
      it.mesh = renderer_->add_mesh(*o.mesh_data);
      it.T_world_model = (T_world_object * o.T_object_mesh).matrix().cast<float>();
    } else if (o.shape == Shape::kCylinder) {
      it.mesh = renderer_->add_mesh(
          render::make_cylinder(0.5 * o.size.x(), 0.5 * o.size.z(), 64, o.texture_tile_m));
      it.T_world_model = to_matrix(T_world_object);
    } else {
      it.mesh = renderer_->add_mesh(render::make_cuboid(o.half_extents(), o.texture_tile_m));
      it.T_world_model = to_matrix(T_world_object);
    }
    it.texture = load_texture(*renderer_, o.texture, &textures);
    it.colour = it.texture >= 0 && !o.is_mesh() ? Eigen::Vector3f(1, 1, 1) : o.colour.cast<float>();
    if (o.is_mesh() && it.texture >= 0) it.colour = Eigen::Vector3f(1, 1, 1);
    it.instance_id = static_cast<uint16_t>(i + 1);
    items.push_back(it);
  }
  scene_items_ = items;
  object_visible_.assign(scene_.objects.size(), true);
  renderer_->set_items(std::move(items));
  std::vector<render::DirectionalLight> lights;
  for (const auto& l : scene_.lights)
    lights.push_back({l.direction.cast<float>(), l.colour.cast<float>(), static_cast<float>(l.intensity)});
  renderer_->set_lights(std::move(lights), static_cast<float>(scene_.ambient));
  renderer_->set_background({0.08f, 0.08f, 0.1f});
}

SimCamera::~SimCamera() = default;

DetectorModel SimCamera::detector_model() const {
  return options_.detector_model.value_or(scene_.detector.model);
}

slam::RgbdFrame to_rgbd_frame(const SimFrame& f) {
  slam::RgbdFrame r;
  r.timestamp = f.timestamp;
  r.index = f.index;
  r.bgr = f.bgr;
  r.depth = f.depth;
  r.K = f.K;
  r.detections = f.detections;
  return r;
}

void SimCamera::set_arm(const arm::ArmModel& model) {
  auto meshes = std::make_unique<ArmMeshes>();
  meshes->meshes = arm::load_arm_link_meshes(model);
  for (const auto& m : meshes->meshes) meshes->render_mesh.push_back(renderer_->add_mesh(arm::arm_render_mesh(m.mesh)));
  arm_ = std::move(meshes);
  arm_model_ = &model;
  arm_q_ = model.home();
}

void SimCamera::set_arm_joints(const arm::JointVector& q) {
  if (!arm_model_) throw std::logic_error("SimCamera::set_arm_joints before set_arm");
  arm_model_->check_size(q);
  arm_q_ = q;
}

void SimCamera::set_object_pose(size_t i, const slam::Isometry3& T_world_object) {
  if (i >= scene_.objects.size())
    throw std::out_of_range("SimCamera::set_object_pose: no object " + std::to_string(i) + " (the scene has " +
                            std::to_string(scene_.objects.size()) + ")");
  const SceneObject& o = scene_.objects[i];
  scene_items_[1 + i].T_world_model =
      o.is_mesh() ? (T_world_object * o.T_object_mesh).matrix().cast<float>() : to_matrix(T_world_object);
}

void SimCamera::set_object_visible(size_t i, bool visible) {
  if (i >= scene_.objects.size())
    throw std::out_of_range("SimCamera::set_object_visible: no object " + std::to_string(i) + " (the scene has " +
                            std::to_string(scene_.objects.size()) + ")");
  object_visible_[i] = visible;
}

void SimCamera::update_items() {
  std::vector<render::RenderItem> items;
  items.reserve(scene_items_.size() + (arm_ ? arm_->meshes.size() : 0));
  items.push_back(scene_items_[0]);
  for (size_t i = 0; i < object_visible_.size(); ++i)
    if (object_visible_[i]) items.push_back(scene_items_[1 + i]);
  if (arm_model_) {
    const auto T_world_mesh = arm::T_world_link_meshes(*arm_model_, arm_->meshes, arm_q_);
    for (size_t k = 0; k < arm_->meshes.size(); ++k) {
      render::RenderItem it;
      it.mesh = arm_->render_mesh[k];
      it.T_world_model = to_matrix(T_world_mesh[k]);
      it.colour = Eigen::Vector3f(1, 1, 1);  // the mesh's vertex colours
      it.instance_id = kArmInstanceId;
      it.specular = 0.3f;
      items.push_back(it);
    }
  }
  renderer_->set_items(std::move(items));
}

render::RenderFrame SimCamera::render_view(const render::RenderCamera& camera) {
  update_items();
  return renderer_->render(camera);
}

SimFrame SimCamera::capture(const slam::Isometry3& T_world_camera, uint64_t index, double timestamp) {
  render::RenderCamera cam;
  cam.K = scene_.camera.intrinsics;
  cam.T_world_camera = T_world_camera;
  cam.near_m = scene_.camera.near_m;
  cam.far_m = scene_.camera.far_m;
  render::RenderFrame rf = render_view(cam);

  SimFrame f;
  f.timestamp = timestamp;
  f.index = index;
  f.T_world_camera = T_world_camera;
  f.K = cam.K;
  f.ids = rf.ids;
  f.depth_clean = rf.depth;
  const uint64_t sensor_seed = options_.seed.value_or(scene_.noise.seed);
  const uint64_t detector_seed = options_.seed.value_or(scene_.detector.seed);
  // The depth model runs beside the RGB noise and the detector (each has its own seed, so
  // the frame is the same as when they run one after another).
  std::future<cv::Mat> depth;
  if (options_.sensor_noise && scene_.noise.enabled) {
    depth = std::async(std::launch::async, [&] {
      return apply_depth_noise(rf.depth, scene_.noise, cam.K.fx, mix_seed(sensor_seed, 2 * index));
    });
    f.bgr = apply_rgb_noise(rf.bgr, scene_.noise, mix_seed(sensor_seed, 2 * index + 1));
  } else {
    SensorNoiseSpec no_noise = scene_.noise;  // range limits still apply, no edges, no noise
    no_noise.edge_threshold_m = 1e9;
    no_noise.edge_threshold_rel = 0.0;
    f.depth = render::recycled_image(rf.depth.rows, rf.depth.cols, CV_32FC1);
    rf.depth.copyTo(f.depth);
    for (int v = 0; v < f.depth.rows; ++v) {
      float* p = f.depth.ptr<float>(v);
      for (int u = 0; u < f.depth.cols; ++u)
        if (p[u] < no_noise.min_range_m || p[u] > no_noise.max_range_m) p[u] = 0.0f;
    }
    f.bgr = rf.bgr;
  }
  if (detector_model() == DetectorModel::kOnnx) {
    if (!onnx_) {
      replay::FastestDetOptions o;
      o.model = scene_.detector.onnx;
      o.score_threshold = scene_.detector.score_threshold;
      onnx_ = std::make_unique<replay::FastestDetDetector>(o);
    }
    f.detections = filter_onnx_detections(onnx_->detect(f.bgr), rf.ids, scene_.detector);
    if (depth.valid()) f.depth = depth.get();
    return f;
  }
  SimDetectorOptions dopt;
  dopt.with_masks = options_.masks && scene_.detector.masks;
  dopt.noise = options_.detector_noise && scene_.detector.enabled;
  f.detections = detect_from_ids(rf.ids, class_of_id_, scene_.detector, dopt,
                                 mix_seed(detector_seed, index));
  if (depth.valid()) f.depth = depth.get();
  return f;
}

}  // namespace activemap::hw::sim
