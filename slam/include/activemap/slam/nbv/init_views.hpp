#pragma once
// The `init` strategy's views (SPEC section 5): four top views, one over each quarter of
// the desk. View k looks at the point 40 % of the way from the desk centre to corner k;
// its eye is `height_m` above the desk, over the point halfway from that target to the
// arm base. The camera thus looks down and away from the arm (about 20-30 deg off
// vertical on the default desk), which the wrist camera of a small arm can reach; views
// that look back at the base are out of the MICO's reach (docs/arm.md). The views
// overlap over the desk centre, so an object there is whole in at least one of them
// (a new object is only made from a box clear of the image border, SPEC 2.2).
// Camera axes: OpenCV, image kept upright.
#include <Eigen/Core>
#include <vector>

#include "activemap/slam/geometry/pose.hpp"

namespace activemap::slam::nbv {

std::vector<Isometry3> init_views(const Eigen::Vector2d& desk_min, const Eigen::Vector2d& desk_max,
                                  double desk_z, const Eigen::Vector2d& base_xy = Eigen::Vector2d::Zero(),
                                  double height_m = 0.50);

}  // namespace activemap::slam::nbv
