#pragma once
// The simulated desk: everything a scene file (YAML, docs/formats.md) describes.
// World frame = the arm base frame: right-handed, z up, metres, radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activemap/slam/geometry/pinhole_camera.hpp"
#include "activemap/slam/geometry/pose.hpp"

namespace activemap::render {
struct MeshData;
}

namespace activemap::hw::sim {

// Shape of an object's ground-truth solid.
enum class Shape { kCuboid, kCylinder };

const char* shape_name(Shape s);

struct DeskSpec {
  Eigen::Vector2d size{0.6, 0.8};     // full extent along world x and y, m
  Eigen::Vector2d centre{0.4, 0.0};   // centre of the top surface in the world, m
  double height = 0.0;                // z of the top surface, m
  double thickness = 0.03;            // m (the desk is a slab, its sides render too)
  std::filesystem::path texture;      // resolved absolute path
  double texture_tile_m = 0.4;        // one texture repeat covers this many metres
  Eigen::Vector2d min_corner() const { return centre - 0.5 * size; }
  Eigen::Vector2d max_corner() const { return centre + 0.5 * size; }
};

struct LightSpec {
  Eigen::Vector3d direction{0.0, 0.0, -1.0};  // direction the light travels (world), unit
  Eigen::Vector3d colour{1.0, 1.0, 1.0};      // linear RGB in [0, 1]
  double intensity = 0.7;
};

struct CameraSpec {
  slam::PinholeCamera intrinsics;
  double near_m = 0.05;  // clip planes of the renderer, m
  double far_m = 4.0;
};

// Depth sigma(z) = a + b (z - z0)^2 (m); RGB noise sigma in 8-bit levels.
// An external camera for the AR videos (not the wrist camera): where it stands and the
// point it looks at, world frame. The default (default_observer) shows the desk and the
// arm together, from the desk's side (-y) and above.
struct ObserverSpec {
  Eigen::Vector3d eye{0.970, -1.133, 0.966};     // world, m (default_observer of the default desk and arm)
  Eigen::Vector3d target{0.345, -0.051, 0.245};  // the point it looks at, world, m
  slam::PinholeCamera intrinsics;            // default 640x480, fx = fy = 525, cx 319.5, cy 239.5
  bool given = false;                        // the scene file has an observer: section
  // OpenCV axes (x right, y down, z forward along target - eye); world z up => image up.
  // Looking straight down (or up) there is no up direction: world +x is image up then.
  // Throws std::invalid_argument when eye and target coincide (the loader rejects that).
  slam::Isometry3 T_world_camera() const;
};

// The default observer for a desk and an arm base (world, m) seen through K: it looks
// from the desk's -y side turned 30 deg towards +x (away from the arm), 30 deg above the
// horizontal, at a point between the arm base and the desk centre chosen so that the
// picture is centred, as close as it can while the desk (top and bottom corners) and the
// arm's region (0.1 m around its base, 0.75 m up) project at least 5 % of the image size
// inside every border (so do the objects on the desk, up to 0.45 m tall or so).
ObserverSpec default_observer(const DeskSpec& desk, const Eigen::Vector3d& arm_base_world,
                              const slam::PinholeCamera& K = {});

struct SensorNoiseSpec {
  bool enabled = true;
  double depth_sigma_a = 0.0012;
  double depth_sigma_b = 0.0019;
  double depth_sigma_z0 = 0.4;
  double disparity_step_px = 0.125;  // disparity quantisation (0 = off)
  double baseline_m = 0.075;         // stereo/projector baseline for the disparity model
  double min_range_m = 0.15;         // depth below this is invalid (0)
  double max_range_m = 3.5;          // depth beyond this is invalid (0)
  double edge_threshold_m = 0.02;    // depth jump to a 4-neighbour that invalidates a pixel,
  double edge_threshold_rel = 0.02;  //   max(edge_threshold_m, edge_threshold_rel * z)
  double rgb_sigma = 2.0;            // 8-bit levels
  uint64_t seed = 1;
};

struct ArmSpec {
  std::filesystem::path urdf;                                 // resolved absolute path
  slam::Isometry3 T_world_base = slam::Isometry3::Identity();  // arm base in the world
  bool has_camera_mount = false;                              // camera_mount given in file
  slam::Isometry3 T_ee_camera = slam::Isometry3::Identity();   // wrist camera mount
  std::vector<double> home_joints;                            // rad; empty = model default
  double encoder_noise_rad = 0.0005;                          // sigma of joint readings
  uint64_t seed = 3;
};

// Where a frame's detections come from: the jitter model (boxes from the id image, with
// the noise below) or the real FastestDet (COCO-80, OpenCV DNN) run on the colour image.
// kRealistic: the jitter model with the parameters of assets/detector/realistic.yaml
// (FastestDet's detection statistics on the renders, boxes without masks; docs/simulator.md,
// "The realistic detector"), the scene's seed and `enabled` kept.
enum class DetectorModel { kJitter, kOnnx, kRealistic };

const char* detector_model_name(DetectorModel m);  // "jitter", "onnx", "realistic"
// "jitter" / "onnx" / "realistic"; nullopt for anything else.
std::optional<DetectorModel> parse_detector_model(const std::string& s);

struct DetectorSpec {
  DetectorModel model = DetectorModel::kJitter;
  // onnx only: the network (resolved; empty = assets/detector/FastestDet.onnx) and the
  // score below which its boxes are dropped.
  std::filesystem::path onnx;
  double score_threshold = 0.55;
  // onnx only: detector name -> scene class (e.g. book -> box). Non-empty: detections
  // whose name is not a key are dropped; empty: every COCO name is kept as it is.
  std::map<std::string, std::string> classes;
  bool enabled = true;
  bool masks = true;            // jitter: each detection carries its object's id pixels (a real detector's boxes have none)
  double jitter_min_px = 2.0;   // each box side moves by a uniform magnitude in
  double jitter_max_px = 5.0;   //   [min, max] with a random sign (0, 0 = off)
  double miss_rate = 0.05;      // probability a visible object is not reported
  double confusion_rate = 0.02; // probability the class is swapped for a confusable one
  double score_mean = 0.85, score_sigma = 0.07;
  int min_pixels = 60;          // fewer visible pixels: not detectable
  uint64_t seed = 7;
  std::map<std::string, std::vector<std::string>> confusions;  // class -> look-alikes
  // Extensions fitted to FastestDet (docs/simulator.md); each is off when absent and then
  // leaves the detections exactly as without it. A negative rate = use miss_rate.
  double miss_rate_small = -1.0;      // objects whose tight box is < small_px tall
  int small_px = 0;                   //   (0 = no small class)
  double miss_rate_truncated = -1.0;  // objects whose visible pixels touch the border
  // False positives: a Poisson number per frame (mean below, 0 = none), drawn from their
  // own random stream after the objects; box sides uniform in the size range (px), class
  // uniform over the scene's classes, score from its own normal.
  double false_positives_per_image = 0.0;
  Eigen::Vector2d false_positive_size_px{20.0, 120.0};
  double false_positive_score_mean = 0.6, false_positive_score_sigma = 0.05;
};

struct SceneObject {
  std::string name;
  std::string class_name;
  Shape shape = Shape::kCuboid;         // shape of the ground-truth solid
  Eigen::Vector2d position{0.0, 0.0};   // centre of the footprint on the desk, m
  double yaw = 0.0;                     // rad, of the ground-truth solid
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // full extents (cylinder: d, d, h), m
  std::filesystem::path texture;        // resolved path, may be empty (then colour)
  double texture_tile_m = 0.0;          // m per texture repeat; 0 = once per face
  Eigen::Vector3d colour{0.7, 0.7, 0.7};
  double mass = 0.2;                    // kg
  int line = 0;                         // line in the scene file (for messages)

  // Mesh objects only: the OBJ file, and T_object_mesh, which maps the raw mesh
  // coordinates (after `scale`) into the ground-truth solid's frame (centred box).
  std::filesystem::path mesh;
  double mesh_scale = 1.0;
  Eigen::Affine3d T_object_mesh = Eigen::Affine3d::Identity();
  std::shared_ptr<const render::MeshData> mesh_data;  // loaded by the scene loader

  bool is_mesh() const { return !mesh.empty(); }
  Eigen::Vector3d half_extents() const { return 0.5 * size; }
  // Pose of the ground-truth solid's centre in the world, given the desk surface z.
  slam::Isometry3 T_world_object(double desk_z) const;
};

struct Scene {
  std::filesystem::path file;  // where it was loaded from
  DeskSpec desk;
  std::vector<LightSpec> lights;
  double ambient = 0.35;
  CameraSpec camera;
  SensorNoiseSpec noise;
  ArmSpec arm;
  DetectorSpec detector;
  ObserverSpec observer;  // always filled: default_observer when the file gives none
  std::vector<SceneObject> objects;

  slam::Isometry3 T_world_object(size_t i) const { return objects[i].T_world_object(desk.height); }
};

}  // namespace activemap::hw::sim
