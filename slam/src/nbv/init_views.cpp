#include "activemap/slam/nbv/init_views.hpp"

namespace activemap::slam::nbv {

std::vector<Isometry3> init_views(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max,
                                  double desk_z, double height_m) {
  const Eigen::Vector2d centre = 0.5 * (desk_min + desk_max);
  const Eigen::Vector2d corners[4] = {{desk_min.x(), desk_min.y()}, {desk_max.x(), desk_min.y()},
                                      {desk_max.x(), desk_max.y()}, {desk_min.x(), desk_max.y()}};
  std::vector<Isometry3> views;
  for (const auto& c : corners) {
    const Eigen::Vector2d eye_xy = centre + 0.6 * (c - centre);
    const Eigen::Vector2d target_xy = centre + 0.15 * (c - centre);
    Isometry3 T;
    camera_look_at({eye_xy.x(), eye_xy.y(), desk_z + height_m}, {target_xy.x(), target_xy.y(), desk_z},
                   &T);
    views.push_back(T);
  }
  return views;
}

}  // namespace activemap::slam::nbv
