#pragma once
// How well a solid explains an object's detections so far: the mean, over its stored
// observations, of the IoU between the detection box and the solid's projected box
// (its eight corners' bounding rectangle, clipped to the image). A solid behind the
// camera scores 0 for that view. Beyond SPEC 2.6: the mapper keeps a refit only when it
// explains the views at least as well as the solid it replaces (more views never make an
// object worse than what the earlier views support). Also the share of an object's points
// a box holds, with which the mapper refuses an optimised cuboid that gives points up.
#include <vector>

#include "activemap/slam/objects/optimise_object.hpp"
#include "activemap/slam/objects/oriented_box.hpp"

namespace activemap::slam::objects {

// In [0, 1]; 0 for no observations.
double observation_consistency(const OrientedBox& box, const std::vector<ObjectObservation>& observations);

}  // namespace activemap::slam::objects

namespace activemap::slam::objects {

// The fraction of `points` (world) inside the box grown by `margin_m` on every side; 0 for
// no points.
double fraction_inside(const OrientedBox& box, const std::vector<Eigen::Vector3d>& points, double margin_m);

}  // namespace activemap::slam::objects
