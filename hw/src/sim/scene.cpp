#include "activemap/hw/sim/scene.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace activemap::hw::sim {

const char* shape_name(Shape s) { return s == Shape::kCylinder ? "cylinder" : "cuboid"; }

const char* detector_model_name(DetectorModel m) {
  return m == DetectorModel::kOnnx ? "onnx" : m == DetectorModel::kRealistic ? "realistic" : "jitter";
}

std::optional<DetectorModel> parse_detector_model(const std::string& s) {
  if (s == "jitter") return DetectorModel::kJitter;
  if (s == "onnx") return DetectorModel::kOnnx;
  if (s == "realistic") return DetectorModel::kRealistic;
  return std::nullopt;
}

slam::Isometry3 SceneObject::T_world_object(double desk_z) const {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(position.x(), position.y(), desk_z + 0.5 * size.z());
  return T;
}

slam::Isometry3 ObserverSpec::T_world_camera() const {
  slam::Isometry3 T;
  // slam::camera_look_at: image down = world down projected onto the image plane; looking
  // straight down or up, image down = world -x (image up = +x).
  if (!eye.allFinite() || !target.allFinite() || (target - eye).norm() < 1e-9 ||
      !slam::camera_look_at(eye, target, &T))
    throw std::invalid_argument("observer: eye and target must be finite and apart");
  return T;
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kAzimuthDeg = 30.0;    // from the desk's -y side towards +x
constexpr double kElevationDeg = 30.0;  // above the horizontal
constexpr double kBorder = 0.05;        // fraction of the image kept free at each border
constexpr double kArmRadiusM = 0.1;     // around the arm base
constexpr double kArmHeightM = 0.75;    // a Kinova MICO stands about 0.7 m tall

// All points project inside the image shrunk by kBorder (and lie in front of the camera).
bool all_inside(const ObserverSpec& o, const std::array<Eigen::Vector3d, 16>& points) {
  const slam::Isometry3 T_camera_world = o.T_world_camera().inverse();
  const slam::PinholeCamera& K = o.intrinsics;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = T_camera_world * p;
    if (q.z() < 0.05) return false;
    const auto uv = K.project(q);
    if (!uv) return false;
    if (uv->x() < kBorder * K.width || uv->x() > (1.0 - kBorder) * K.width || uv->y() < kBorder * K.height ||
        uv->y() > (1.0 - kBorder) * K.height)
      return false;
  }
  return true;
}

// Puts o->eye at the nearest distance along `away` from o->target that shows all the
// points (moving away along the view axis only shrinks the picture towards the
// principal point, so bisect on "everything inside"); returns the distance.
double nearest_distance(ObserverSpec* o, const std::array<Eigen::Vector3d, 16>& points, const Eigen::Vector3d& away) {
  double near = 0.1, far = 0.1;
  for (int i = 0; i < 40; ++i) {
    o->eye = o->target + far * away;
    if (all_inside(*o, points)) break;
    near = far;
    far *= 2.0;
  }
  for (int i = 0; i < 50; ++i) {
    const double d = 0.5 * (near + far);
    o->eye = o->target + d * away;
    (all_inside(*o, points) ? far : near) = d;
  }
  o->eye = o->target + far * away;
  return far;
}

}  // namespace

ObserverSpec default_observer(const DeskSpec& desk, const Eigen::Vector3d& arm_base_world,
                              const slam::PinholeCamera& K) {
  ObserverSpec o;
  o.intrinsics = K;
  o.given = false;
  // What must be in view: the desk's corners (top and bottom) and the arm's region (a
  // box around the base from the base up), as 16 points; the first target is the centre
  // of their bounding box.
  std::array<Eigen::Vector3d, 16> points;
  const Eigen::Vector2d lo = desk.min_corner(), hi = desk.max_corner();
  for (int i = 0; i < 4; ++i) {
    points[static_cast<size_t>(i)] = {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), desk.height};
    points[static_cast<size_t>(i + 4)] = {i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), desk.height - desk.thickness};
  }
  for (int i = 0; i < 8; ++i)
    points[static_cast<size_t>(8 + i)] =
        arm_base_world + Eigen::Vector3d(i & 1 ? kArmRadiusM : -kArmRadiusM, i & 2 ? kArmRadiusM : -kArmRadiusM,
                                         i & 4 ? kArmHeightM : 0.0);
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  o.target = box.center();
  const double az = kAzimuthDeg * kDeg, el = kElevationDeg * kDeg;
  const Eigen::Vector3d away(std::cos(el) * std::sin(az), -std::cos(el) * std::cos(az), std::sin(el));
  // The nearest distance that shows everything, then the target moved so that the
  // points' image is centred, a few times over (each round gets closer).
  for (int round = 0; round < 6; ++round) {
    const double d = nearest_distance(&o, points, away);
    const slam::Isometry3 T_world_camera = o.T_world_camera();
    const slam::Isometry3 T_camera_world = T_world_camera.inverse();
    Eigen::AlignedBox2d image;
    for (const Eigen::Vector3d& p : points) {
      const auto uv = o.intrinsics.project(T_camera_world * p);
      if (uv) image.extend(*uv);
    }
    const Eigen::Vector2d c = image.center();
    o.target = T_world_camera * o.intrinsics.backproject(c.x(), c.y(), d);
  }
  nearest_distance(&o, points, away);
  return o;
}

}  // namespace activemap::hw::sim
