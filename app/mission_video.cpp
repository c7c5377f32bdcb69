#include "mission_video.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "ar_map_solids.hpp"

namespace activemap::app {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

constexpr double kSheetEveryS = 2.0;  // a frame for the contact sheets every this much mission time

void caption(cv::Mat& img, const std::string& text) {
  if (text.empty()) return;
  const int h = 22;
  cv::Mat band = img(cv::Rect(0, img.rows - h, img.cols, h));
  band *= 0.45;
  cv::putText(img, text, cv::Point(6, img.rows - 6), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(240, 240, 240), 1,
              cv::LINE_AA);
}

std::vector<cv::Mat> eight_of(const std::vector<cv::Mat>& kept) {
  std::vector<cv::Mat> out;
  const size_t n = kept.size();
  for (size_t k = 0; k < 8 && n > 0; ++k) out.push_back(kept[std::min(n - 1, k * (n - 1) / 7)]);
  return out;
}

}  // namespace

MissionVideo::MissionVideo(hw::sim::SimCamera& camera, const hw::arm::ArmModel& model, const hw::sim::Scene& scene,
                           const std::filesystem::path& out_dir, double fps, bool window)
    : camera_(camera), model_(model), scene_(scene), meshes_(hw::arm::load_arm_link_meshes(model)) {
  for (const auto& m : meshes_) occluder_meshes_.push_back(compositor_.add_occluder_mesh(hw::arm::arm_render_mesh(m.mesh)));
  std::vector<render::DirectionalLight> lights;
  for (const auto& l : scene.lights)
    lights.push_back({l.direction.cast<float>(), l.colour.cast<float>(), static_cast<float>(l.intensity)});
  if (lights.empty()) lights.push_back({});
  compositor_.set_lights(std::move(lights), static_cast<float>(scene.ambient));
  compositor_.set_desk_height(scene.desk.height);
  observer_camera_.K = scene.observer.intrinsics;
  observer_camera_.T_world_camera = scene.observer.T_world_camera();
  observer_camera_.near_m = 0.05;
  observer_camera_.far_m = 6.0;
  const slam::PinholeCamera& K = scene.camera.intrinsics;
  wrist_ = std::make_unique<render::VideoWriter>(out_dir / "wrist.mp4", cv::Size(K.width, K.height), fps);
  observer_ = std::make_unique<render::VideoWriter>(
      out_dir / "observer.mp4", cv::Size(observer_camera_.K.width, observer_camera_.K.height), fps);
  if (window) window_ = std::make_unique<render::WindowViewer>(observer_camera_.K.width, observer_camera_.K.height,
                                                               "activemap session: " + scene.file.filename().string());
}

MissionVideo::~MissionVideo() = default;

int MissionVideo::add_model(const ArModel& model) { return compositor_.add_model(model.gltf); }

bool MissionVideo::add_frame(const MissionFrame& f) {
  compositor_.set_solids(ar_solids_of_map(f.map));
  std::vector<render::ArOccluder> occluders;
  const std::vector<slam::Isometry3> poses = hw::arm::T_world_link_meshes(model_, meshes_, f.q);
  for (size_t i = 0; i < meshes_.size(); ++i)
    occluders.push_back({occluder_meshes_[i], poses[i].matrix().cast<float>()});
  compositor_.set_occluders(occluders);

  auto t = Clock::now();
  const slam::Isometry3 T_world_wrist = model_.T_world_camera(f.q);
  const hw::sim::SimFrame wrist = camera_.capture(T_world_wrist, index_, f.time_s);
  wrist_ms_ += ms_since(t);
  t = Clock::now();
  const render::RenderFrame observed = camera_.render_view(observer_camera_);
  observer_ms_ += ms_since(t);

  t = Clock::now();
  render::RenderCamera wrist_camera;
  wrist_camera.K = wrist.K;
  wrist_camera.T_world_camera = T_world_wrist;
  wrist_camera.near_m = scene_.camera.near_m;
  wrist_camera.far_m = scene_.camera.far_m;
  render::ArFrame w = compositor_.compose(wrist_camera, wrist.bgr, f.models);
  render::ArFrame o = compositor_.compose(observer_camera_, observed.bgr, f.models);
  compose_ms_ += ms_since(t);
  caption(w.bgr, f.caption);
  caption(o.bgr, f.caption);
  wrist_->write(w.bgr);
  observer_->write(o.bgr);
  last_observer_ = o.bgr;
  last_wrist_ = wrist;
  last_observer_mask_ = o.virtual_mask;
  if (f.time_s >= next_keep_s_) {
    wrist_kept_.push_back(w.bgr.clone());
    observer_kept_.push_back(o.bgr.clone());
    next_keep_s_ = f.time_s + kSheetEveryS;
  }
  ++index_;
  if (window_ && !window_->show(o.bgr)) {
    window_.reset();
    return false;
  }
  return true;
}

void MissionVideo::close() {
  wrist_->close();
  observer_->close();
}

cv::Mat MissionVideo::wrist_sheet() const { return render::make_contact_sheet(eight_of(wrist_kept_), 4, 320); }
cv::Mat MissionVideo::observer_sheet() const { return render::make_contact_sheet(eight_of(observer_kept_), 4, 320); }

MissionVideoStats MissionVideo::stats() const {
  MissionVideoStats s;
  s.frames = static_cast<int>(index_);
  const double n = std::max<double>(1.0, static_cast<double>(index_));
  s.wrist_capture_ms = wrist_ms_ / n;
  s.observer_render_ms = observer_ms_ / n;
  s.compose_ms = compose_ms_ / n;
  return s;
}

}  // namespace activemap::app
