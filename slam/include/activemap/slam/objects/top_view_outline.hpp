#pragma once
// The outline of a point set's top view: per 5-deg sector about the centroid, the
// farthest point (at most 72 points, in sector order). Shared by the geometric shape
// choice and the circle fit of real clouds: both fit shapes to the outline so that the
// interior (a top face) does not pull the fit in.
#include <Eigen/Core>
#include <vector>

namespace activemap::slam::objects {

std::vector<Eigen::Vector2d> top_view_outline(const std::vector<Eigen::Vector2d>& top);

}  // namespace activemap::slam::objects
