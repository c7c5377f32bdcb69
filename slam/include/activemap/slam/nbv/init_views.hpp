#pragma once
// The `init` strategy's views (SPEC section 5): four top views over the desk corners.
// Each eye is above the point 60 % of the way from the desk centre to a corner, at
// `height_m` above the desk surface, looking at the point 15 % of the way, so the four
// views overlap over the middle of the desk. Camera axes: OpenCV, image kept upright.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::nbv {

std::vector<Isometry3> init_views(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max,
                                  double desk_z, double height_m = 0.45);

}  // namespace activemap::slam::nbv
