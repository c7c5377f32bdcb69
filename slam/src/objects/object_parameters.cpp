#include "activemap/slam/objects/object_parameters.hpp"

#include <cmath>

namespace activemap::slam::objects {

ObjectParameters object_parameters_from_box(const OrientedBox& box) {
  const Eigen::Vector3d rpy = rpy_from_rotation(box.R_world_object);
  ObjectParameters x{};
  for (int k = 0; k < 3; ++k) {
    x[k] = box.centre[k];
    x[3 + k] = rpy[k];
    x[6 + k] = std::log(std::max(box.half_extents[k], 1e-6));
  }
  return x;
}

OrientedBox box_from_object_parameters(const ObjectParameters& x) {
  OrientedBox b;
  b.centre = Eigen::Vector3d(x[0], x[1], x[2]);
  b.R_world_object = rotation_from_rpy(x[3], x[4], x[5]);
  b.half_extents = Eigen::Vector3d(std::exp(x[6]), std::exp(x[7]), std::exp(x[8]));
  return b;
}

}  // namespace activemap::slam::objects
