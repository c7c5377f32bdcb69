#pragma once
// The AR compositor: one frame = the camera image as background, the real objects' solids
// (the object map's cuboids and cylinders, or the sensor's depth image) written into the
// depth buffer only, so that real objects hide virtual ones, then the virtual glTF models
// with Phong lighting, a soft contact shadow on the desk under each model, and optionally
// the map's wireframe. Frames come out at the camera resolution. One EGL context of its
// own; use it from one thread.
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "activemap/render/gltf_model.hpp"
#include "activemap/render/mesh_data.hpp"
#include "activemap/render/offscreen_renderer.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::render {

// A real object's solid (from the object map), world frame.
struct ArSolid {
  enum class Kind { cuboid, cylinder };
  Kind kind = Kind::cuboid;
  slam::Isometry3 T_world_solid = slam::Isometry3::Identity();  // centre of the solid
  Eigen::Vector3d half_extents{0.05, 0.05, 0.05};               // m; cylinder (r, r, h/2), axis z
};

// One placed virtual model.
struct ArInstance {
  int model = -1;                                                  // from add_model
  Eigen::Matrix4f T_world_model = Eigen::Matrix4f::Identity();     // may include scale
};

// A real thing whose geometry the robot knows (its own arm's links at forward
// kinematics): a mesh from add_occluder_mesh placed in the world. Drawn into the depth
// buffer only (never colour), so it hides the virtual models behind it.
struct ArOccluder {
  int mesh = -1;                                                // from add_occluder_mesh
  Eigen::Matrix4f T_world_mesh = Eigen::Matrix4f::Identity();  // may include scale
};

enum class ArOcclusion {
  map_solids,    // the map's solids and the occluders hide virtual models
  sensor_depth,  // the depth image does (0 = no measurement = nothing in front), and the
                 // occluders too (the arm may be missing from a noisy depth image)
  none,          // virtual models are drawn over everything (occluders ignored)
};

struct ArOptions {
  ArOcclusion occlusion = ArOcclusion::map_solids;
  bool contact_shadow = true;
  float shadow_strength = 0.55f;   // darkening at the centre of a model resting on the desk
  float shadow_fade_m = 0.25f;     // the shadow vanishes when the model is this high up
  bool wireframe = false;          // draw the map's solids as lines
  Eigen::Vector3f wireframe_colour{0.1f, 0.9f, 0.3f};
};

struct ArFrame {
  cv::Mat bgr;           // CV_8UC3, camera size
  cv::Mat virtual_mask;  // CV_8UC1, 255 where a virtual model is visible, else 0
};

class ArCompositor {
 public:
  ArCompositor();  // throws RenderError when no EGL/GL context can be made
  ~ArCompositor();
  ArCompositor(const ArCompositor&) = delete;
  ArCompositor& operator=(const ArCompositor&) = delete;

  int add_model(const GltfModel& model);  // uploads meshes and textures; returns its index
  void set_solids(const std::vector<ArSolid>& solids);  // throws RenderError on a bad solid
  // Uploads an occluder mesh (model frame, m); returns its index. Throws RenderError on
  // an invalid mesh (MeshData::valid) or non-finite positions.
  int add_occluder_mesh(const MeshData& mesh);
  // The occluders drawn by the next compose() calls (replaces the earlier ones). Throws
  // RenderError on an unknown mesh index or a non-finite pose; then nothing changes. The
  // wireframe does not draw them.
  void set_occluders(std::vector<ArOccluder> occluders);
  // The desk plane the contact shadows lie on: z = z_m (a world with z up), or any plane
  // normal . x + d = 0 with its normal pointing up (normal of any length > 0; a recorded
  // camera's world, whose up is the table's normal). Throws RenderError on a zero normal.
  void set_desk_height(double z_m) { set_desk_plane(Eigen::Vector3d::UnitZ(), -z_m); }
  void set_desk_plane(const Eigen::Vector3d& normal, double d);
  void set_lights(std::vector<DirectionalLight> lights, float ambient);

  // camera_bgr: CV_8UC3 of the camera's size (the background); sensor_depth: CV_32FC1
  // metres of the same size, needed only for ArOcclusion::sensor_depth.
  ArFrame compose(const RenderCamera& camera, const cv::Mat& camera_bgr, const std::vector<ArInstance>& instances,
                  const ArOptions& options = {}, const cv::Mat& sensor_depth = cv::Mat());

  std::string renderer_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Eigen::Matrix4f T_world_desk_ = Eigen::Matrix4f::Identity();  // z along the desk's normal, origin on it
};

}  // namespace activemap::render
