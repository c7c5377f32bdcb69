#include "activemap/hw/sim/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "activemap/slam/nbv/init_views.hpp"

namespace activemap::hw::sim {

namespace {
slam::Isometry3 blend(const slam::Isometry3& a, const slam::Isometry3& b, double s) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  T.linear() = Eigen::Quaterniond(a.rotation()).slerp(s, Eigen::Quaterniond(b.rotation())).toRotationMatrix();
  return T;
}

// The centre of the objects' true solids' bounding box and the radius of the sphere about
// it through their farthest corner (the desk's centre and half diagonal without objects).
std::pair<Eigen::Vector3d, double> objects_sphere(const Scene& scene) {
  if (scene.objects.empty())
    return {Eigen::Vector3d(scene.desk.centre.x(), scene.desk.centre.y(), scene.desk.height),
            0.5 * scene.desk.size.norm()};
  std::vector<Eigen::Vector3d> corners;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const slam::Isometry3 T = scene.T_world_object(i);
    const Eigen::Vector3d h = scene.objects[i].half_extents();
    for (int k = 0; k < 8; ++k)
      corners.push_back(T * Eigen::Vector3d((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z()));
  }
  Eigen::Vector3d lo = corners.front(), hi = lo;
  for (const auto& c : corners) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  double r = 0.0;
  for (const auto& c : corners) r = std::max(r, (c - centre).norm());
  return {centre, r};
}
}  // namespace

std::optional<std::vector<slam::Isometry3>> camera_path(const Scene& scene, const std::string& name,
                                                        const CameraPathOptions& o) {
  std::vector<slam::Isometry3> path;
  if (name == "init") {
    const auto views = slam::nbv::init_views(scene.desk.min_corner(), scene.desk.max_corner(), scene.desk.height);
    const int n = o.frames > 0 ? o.frames : 61;
    const int legs = static_cast<int>(views.size()) - 1;
    if (legs < 1 || n < 2) return std::vector<slam::Isometry3>(views.begin(), views.end());
    for (int i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) * legs / (n - 1);
      const int leg = std::min(legs - 1, static_cast<int>(u));
      const double s = u - leg;
      const double smooth = s * s * (3.0 - 2.0 * s);  // zero speed at each view
      path.push_back(blend(views[static_cast<size_t>(leg)], views[static_cast<size_t>(leg) + 1], smooth));
    }
    return path;
  }
  if (name == "orbit") {
    const int n = o.frames > 0 ? o.frames : 90;
    const Eigen::Vector3d target(scene.desk.centre.x(), scene.desk.centre.y(), scene.desk.height);
    const Eigen::Vector3d centre(0.6 * scene.desk.centre.x(), 0.6 * scene.desk.centre.y(),
                                 scene.desk.height + o.orbit_height_m);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      const Eigen::Vector3d eye = centre + o.orbit_radius_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      slam::Isometry3 T;
      slam::camera_look_at(eye, target, &T);
      path.push_back(T);
    }
    return path;
  }
  if (name == "ring") {
    const int n = o.frames > 0 ? o.frames : 24;
    const auto [target, radius] = objects_sphere(scene);
    const auto& K = scene.camera.intrinsics;
    const double half_fov = std::atan(0.5 * K.height / K.fy);
    const double fill = std::clamp(o.ring_fill, 0.05, 1.0);
    const double distance = std::max(radius, 0.05) / std::tan(fill * half_fov);
    const double elevation = o.ring_elevation_deg * std::numbers::pi / 180.0;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      const Eigen::Vector3d eye = target + distance * Eigen::Vector3d(std::cos(elevation) * std::cos(a),
                                                                      std::cos(elevation) * std::sin(a), std::sin(elevation));
      slam::Isometry3 T;
      slam::camera_look_at(eye, target, &T);
      path.push_back(T);
    }
    return path;
  }
  return std::nullopt;
}

}  // namespace activemap::hw::sim
