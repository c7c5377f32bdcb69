// A contact sheet of scene files: each scene rendered from one camera (noise off, no arm),
// its file name and object count written on it, tiled four to a row (docs/simulator.md).
//   scene_sheet OUT.png "ex ey ez tx ty tz" SCENE.yaml...
// The camera: at eye, looking at target (world, m), image upright; the scenes' own
// intrinsics. docs/images/household_scenes.png is
//   scene_sheet docs/images/household_scenes.png "0.0 -0.36 0.66 0.42 0.0 0.0" assets/scenes/household/*.yaml
#include <cstdio>
#include <exception>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "activemap/hw/sim/scene_loader.hpp"
#include "activemap/hw/sim/sim_camera.hpp"
#include "activemap/render/video_writer.hpp"
#include "activemap/slam/geometry/pose.hpp"
#include "activemap/slam/io/atomic_file.hpp"

namespace sim = activemap::hw::sim;
namespace slam = activemap::slam;

namespace {

constexpr int kColumns = 4;
constexpr int kTileWidthPx = 380;

bool parse_look_at(const std::string& text, Eigen::Vector3d* eye, Eigen::Vector3d* target) {
  std::istringstream in(text);
  double v[6];
  for (double& x : v)
    if (!(in >> x)) return false;
  std::string rest;
  if (in >> rest) return false;
  *eye = {v[0], v[1], v[2]};
  *target = {v[3], v[4], v[5]};
  return true;
}

// The label in a dark band at the top, large enough to read on a tile.
void label(cv::Mat* img, const std::string& text) {
  cv::rectangle(*img, cv::Rect(0, 0, img->cols, 40), cv::Scalar(20, 20, 20), cv::FILLED);
  cv::putText(*img, text, cv::Point(10, 29), cv::FONT_HERSHEY_SIMPLEX, 0.9, cv::Scalar(240, 240, 240), 2, cv::LINE_AA);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: scene_sheet OUT.png \"ex ey ez tx ty tz\" SCENE.yaml...\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  Eigen::Vector3d eye, target;
  slam::Isometry3 T_world_camera;
  if (!parse_look_at(argv[2], &eye, &target) || !slam::camera_look_at(eye, target, &T_world_camera)) {
    std::fprintf(stderr, "scene_sheet: the camera must be six numbers \"ex ey ez tx ty tz\" (m), eye != target, got '%s'\n",
                 argv[2]);
    return 2;
  }
  std::vector<cv::Mat> tiles;
  for (int a = 3; a < argc; ++a) {
    const sim::SceneLoadResult r = sim::load_scene(argv[a]);
    if (!r.scene) {
      for (const auto& e : r.errors) std::fprintf(stderr, "scene_sheet: %s\n", e.str().c_str());
      return 2;
    }
    try {
      sim::SimCameraOptions no_noise;
      no_noise.sensor_noise = false;
      no_noise.detector_noise = false;
      sim::SimCamera camera(*r.scene, no_noise);
      activemap::render::RenderCamera cam;
      cam.K = r.scene->camera.intrinsics;
      cam.T_world_camera = T_world_camera;
      cam.near_m = r.scene->camera.near_m;
      cam.far_m = r.scene->camera.far_m;
      cv::Mat img = camera.render_view(cam).bgr.clone();
      label(&img, std::filesystem::path(argv[a]).stem().string() + " (" + std::to_string(r.scene->objects.size()) +
                      " objects)");
      tiles.push_back(img);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "scene_sheet: %s: %s\n", argv[a], e.what());
      return 1;
    }
  }
  // 5 bits a channel: a third of the PNG's size, the renders' smooth shading barely banded
  cv::Mat sheet = activemap::render::make_contact_sheet(tiles, kColumns, kTileWidthPx);
  cv::bitwise_and(sheet, cv::Scalar(0xF8, 0xF8, 0xF8), sheet);
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", sheet, png,
                    {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    std::fprintf(stderr, "scene_sheet: cannot encode the PNG\n");
    return 1;
  }
  try {
    slam::io::write_file_atomic(out, png);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scene_sheet: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s: %zu scenes, %zu bytes\n", out.string().c_str(), tiles.size(), png.size());
  return 0;
}
