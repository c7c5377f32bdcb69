#pragma once
// Headless renderer of a textured scene into three images per frame: RGB (8-bit BGR),
// metric depth (float metres along the camera z axis, 0 where nothing was hit) and
// instance ids (16-bit, 0 where nothing was hit). Phong shading with directional lights,
// no shadows. One EGL context per renderer; use it from one thread.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/render/mesh_data.hpp"
#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::render {

struct RenderItem {
  int mesh = -1;     // from add_mesh
  int texture = -1;  // from add_texture, -1 = plain colour
  Eigen::Vector3f colour{1, 1, 1};                       // multiplies texture and vertex colour
  Eigen::Matrix4f T_world_model = Eigen::Matrix4f::Identity();  // may include scale
  uint16_t instance_id = 0;
  float specular = 0.15f;
};

struct DirectionalLight {
  Eigen::Vector3f direction{0, 0, -1};  // direction the light travels, world frame
  Eigen::Vector3f colour{1, 1, 1};
  float intensity = 0.7f;
};

struct RenderFrame {
  cv::Mat bgr;    // CV_8UC3
  cv::Mat depth;  // CV_32FC1, metres, 0 = nothing
  cv::Mat ids;    // CV_16UC1, 0 = nothing
};

struct RenderCamera {
  slam::PinholeCamera K;
  slam::Isometry3 T_world_camera = slam::Isometry3::Identity();  // OpenCV camera axes
  double near_m = 0.05, far_m = 4.0;
};

class OffscreenRenderer {
 public:
  OffscreenRenderer();  // throws RenderError when no EGL/GL context can be made
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  int add_mesh(const MeshData& mesh);        // throws RenderError on an invalid mesh
  int add_texture(const cv::Mat& bgr8);      // throws RenderError on an empty/bad image
  void set_items(std::vector<RenderItem> items);
  void set_lights(std::vector<DirectionalLight> lights, float ambient);
  void set_background(const Eigen::Vector3f& rgb) { background_ = rgb; }

  RenderFrame render(const RenderCamera& camera);
  std::string renderer_name() const;  // GL_RENDERER string

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Vector3f background_{0.0f, 0.0f, 0.0f};
};

}  // namespace activemap::render
