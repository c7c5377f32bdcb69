#include "place_video.hpp"

#include <chrono>
#include <stdexcept>

#include "activemap/render/mesh_data.hpp"

namespace activemap::app {
namespace {

Eigen::Matrix4f scaled(const Eigen::Isometry3d& T, const Eigen::Vector3d& size) {
  Eigen::Matrix4d M = T.matrix();
  M.block<3, 3>(0, 0) = T.linear() * size.asDiagonal();
  return M.cast<float>();
}

Eigen::Vector3f class_colour(const std::string& cls) {
  if (cls == "cup") return {0.85f, 0.35f, 0.25f};
  if (cls == "bottle") return {0.25f, 0.55f, 0.85f};
  if (cls == "block") return {0.95f, 0.8f, 0.2f};
  return {0.6f, 0.6f, 0.6f};
}

}  // namespace

PlaceVideo::PlaceVideo(const hw::sim::Scene& scene, const hw::grasp::GripperGeometry& gripper,
                       const std::filesystem::path& requested, double fps, const hw::Manipulator* arm,
                       const hw::arm::ArmModel* arm_model)
    : scene_(scene), gripper_(gripper), arm_(arm) {
  if ((arm == nullptr) != (arm_model == nullptr))
    throw std::invalid_argument("PlaceVideo: the arm needs both the manipulator and its model");
  if (arm_model) {
    hw::sim::SimCameraOptions no_noise;
    no_noise.sensor_noise = false;
    no_noise.detector_noise = false;
    no_noise.masks = false;
    sim_camera_ = std::make_unique<hw::sim::SimCamera>(scene, no_noise);
    sim_camera_->set_arm(*arm_model);
  } else {
    renderer_ = std::make_unique<render::OffscreenRenderer>();
  }
  if (renderer_) {
    cube_ = renderer_->add_mesh(render::make_cuboid(Eigen::Vector3d::Constant(0.5), 0.0));
    cylinder_ = renderer_->add_mesh(render::make_cylinder(0.5, 0.5, 32, 0.0));
  }
  std::vector<render::DirectionalLight> lights;
  for (const auto& l : scene.lights) {
    render::DirectionalLight d;
    d.direction = l.direction.cast<float>();
    d.colour = l.colour.cast<float>();
    d.intensity = static_cast<float>(l.intensity);
    lights.push_back(d);
  }
  if (lights.empty()) lights.push_back({});
  if (renderer_) {
    renderer_->set_lights(lights, static_cast<float>(scene.ambient));
    renderer_->set_background({0.08f, 0.08f, 0.1f});
  }
  // Behind and above the arm's base, looking at the desk's centre (OpenCV axes).
  const Eigen::Vector3d eye(-0.45, 0.0, 0.80);
  const Eigen::Vector3d target(scene.desk.centre.x(), scene.desk.centre.y(), scene.desk.height + 0.12);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera_.T_world_camera.linear().col(0) = x;
  camera_.T_world_camera.linear().col(1) = z.cross(x);
  camera_.T_world_camera.linear().col(2) = z;
  camera_.T_world_camera.translation() = eye;
  camera_.K.width = 640;
  camera_.K.height = 480;
  camera_.K.fx = camera_.K.fy = 520.0;
  camera_.K.cx = 319.5;
  camera_.K.cy = 239.5;
  writer_ = std::make_unique<render::VideoWriter>(requested, cv::Size(camera_.K.width, camera_.K.height), fps);
}

void PlaceVideo::add_frame(const physics::GraspWorld& world, double pad_front_z_m) {
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat bgr = sim_camera_ ? render_scene(world) : render_solids(world, pad_front_z_m);
  render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++frames_;
  writer_->write(bgr);
  if (world.time_s() >= next_keep_s_) {
    kept_.push_back(bgr.clone());
    next_keep_s_ = world.time_s() + kSheetEveryS;
  }
}

cv::Mat PlaceVideo::render_scene(const physics::GraspWorld& world) {
  for (size_t i = 0; i < world.object_count() && i < scene_.objects.size(); ++i) {
    const bool present = world.present(i);
    sim_camera_->set_object_visible(i, present);
    if (present) sim_camera_->set_object_pose(i, world.object_pose(i));
  }
  const hw::ArmReading reading = arm_->reading();
  if (reading.q.size() > 0) sim_camera_->set_arm_joints(reading.q);
  render::RenderCamera camera = camera_;
  camera.near_m = scene_.camera.near_m;
  camera.far_m = std::max(scene_.camera.far_m, 4.0);
  return sim_camera_->render_view(camera).bgr;
}

cv::Mat PlaceVideo::render_solids(const physics::GraspWorld& world, double pad_front_z_m) {
  std::vector<render::RenderItem> items;
  render::RenderItem desk;
  desk.mesh = cube_;
  desk.colour = {0.55f, 0.42f, 0.3f};
  Eigen::Isometry3d T_desk = Eigen::Isometry3d::Identity();
  T_desk.translation() = Eigen::Vector3d(scene_.desk.centre.x(), scene_.desk.centre.y(),
                                         scene_.desk.height - 0.5 * scene_.desk.thickness);
  desk.T_world_model = scaled(T_desk, Eigen::Vector3d(scene_.desk.size.x(), scene_.desk.size.y(), scene_.desk.thickness));
  items.push_back(desk);
  for (size_t i = 0; i < world.object_count(); ++i) {
    if (!world.present(i)) continue;
    const physics::GraspObject& o = world.object(i);
    render::RenderItem it;
    it.mesh = o.shape == slam::ObjectShape::cylinder ? cylinder_ : cube_;
    it.colour = i < scene_.objects.size() ? class_colour(scene_.objects[i].class_name) : Eigen::Vector3f(0.6f, 0.6f, 0.6f);
    it.T_world_model = scaled(world.object_pose(i), o.size);
    it.instance_id = static_cast<uint16_t>(i + 1);
    items.push_back(it);
  }
  // The gripper: the palm box and the two pads at the current gap.
  const Eigen::Isometry3d T_ee = world.ee_pose();
  render::RenderItem palm;
  palm.mesh = cube_;
  palm.colour = {0.2f, 0.2f, 0.22f};
  palm.T_world_model =
      scaled(T_ee * Eigen::Translation3d(0.5 * (gripper_.palm_min + gripper_.palm_max)), gripper_.palm_max - gripper_.palm_min);
  items.push_back(palm);
  const double gap = world.finger_gap_m();
  for (int k = 0; k < 2; ++k) {
    const double s = k == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d c(s * (0.5 * gap + 0.5 * gripper_.pad_thickness_m), gripper_.pad_centre_y_m,
                            pad_front_z_m - 0.5 * gripper_.pad_length_m);
    render::RenderItem pad;
    pad.mesh = cube_;
    pad.colour = {0.75f, 0.75f, 0.78f};
    pad.T_world_model = scaled(T_ee * Eigen::Translation3d(c), Eigen::Vector3d(gripper_.pad_thickness_m,
                                                                              gripper_.pad_width_m, gripper_.pad_length_m));
    items.push_back(pad);
  }
  renderer_->set_items(std::move(items));
  return renderer_->render(camera_).bgr;
}

cv::Mat PlaceVideo::contact_sheet() const {
  std::vector<cv::Mat> eight;
  const size_t n = kept_.size();
  for (size_t k = 0; k < 8 && n > 0; ++k) eight.push_back(kept_[std::min(n - 1, k * (n - 1) / 7)]);
  return render::make_contact_sheet(eight, 4, 320);
}

}  // namespace activemap::app
