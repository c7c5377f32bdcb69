#include "activemap/hw/sim/camera_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "activemap/slam/nbv/init_views.hpp"

namespace activemap::hw::sim {

namespace {
slam::Isometry3 blend(const slam::Isometry3& a, const slam::Isometry3& b, double s) {
  slam::Isometry3 T = slam::Isometry3::Identity();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  T.linear() = Eigen::Quaterniond(a.rotation()).slerp(s, Eigen::Quaterniond(b.rotation())).toRotationMatrix();
  return T;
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
  return std::nullopt;
}

}  // namespace activemap::hw::sim
