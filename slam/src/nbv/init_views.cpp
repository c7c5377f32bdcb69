#include "activemap/slam/nbv/init_views.hpp"

namespace activemap::slam::nbv {

std::vector<Isometry3> init_views(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max,
                                  double desk_z, const Eigen::Vector2d& base_xy, double height_m) {
  const Eigen::Vector2d centre = 0.5 * (desk_min + desk_max);
  const Eigen::Vector2d corners[4] = {{desk_min.x(), desk_min.y()}, {desk_max.x(), desk_min.y()},
                                      {desk_max.x(), desk_max.y()}, {desk_min.x(), desk_max.y()}};
  std::vector<Isometry3> views;
  for (const auto& c : corners) {
    const Eigen::Vector2d target = centre + 0.4 * (c - centre);
    const Eigen::Vector2d eye = target + 0.5 * (base_xy - target);
    Isometry3 T;
    camera_look_at({eye.x(), eye.y(), desk_z + height_m}, {target.x(), target.y(), desk_z}, &T);
    views.push_back(T);
  }
  return views;
}

}  // namespace activemap::slam::nbv
